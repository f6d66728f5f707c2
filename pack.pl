name(qgolog).
version('0.1.0').
title('QGolog: Golog reasoning under qualitative, graded beliefs').
author('QGolog team', 'qgolog@example.org').
home('https://example.org/qgolog').
requires(prolog >= '9.0').
