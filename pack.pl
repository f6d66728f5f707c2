name(qgolog).
version('0.1.0').
title('QGolog: Golog reasoning for agents with qualitative, graded beliefs (the moving blocks problem)').
keywords([golog, indigolog, 'situation calculus', planning, belief, qualitative]).
author('The QGolog developers', '').
requires(prolog >= '9.0').
