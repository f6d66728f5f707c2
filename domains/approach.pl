/*  Approaching an object: a second graded-belief domain of QGolog.

    The paper's future work names "the qualitative representation of
    moving objects".  Here a robot approaches an object whose distance it
    sees only as touching / near / far.  Distances are counted in
    odometry steps; the scale (qbelief's "distance" scale, prolog/qgolog/approach)
    is

        touching  0        near  1-4        far  5-8

    so, as in the paper, the granularity is 4 and the robot keeps graded
    beliefs far / near / touching with the triangular model: seen far, it
    believes far with degree 1 (the prototype, 8 steps); every step
    forward moves a quarter of a degree from the farthest quality that
    has any to the next nearer one, every step back the other way (belief
    saturates at far).  The main belief switches when the new degree is
    above 0.5, exactly like the paper's believe(n).

    Sensing is IndiGolog's: `look(O)` is a sensing action whose result (the
    quality seen) becomes the value of the fluent `seen(O)`
    (senses(look(O), seen(O))); `recalibrate(O)` then resets the degrees to what
    was seen.  Offline the result of `look` is unknown, so `careful` only
    runs online (qgolog online --domain domains/approach.pl).

    Run it:   bin/qgolog run domains/approach.pl --proc main
              bin/qgolog run domains/approach.pl --proc 'reach(near)'
              bin/qgolog online --domain domains/approach.pl --proc careful --distance 6
*/

/* The object (Fig. 5's col/1, here one object). */

object(cup).

/* Qualities of distance, nearest first. */

quality(touching).
quality(near).
quality(far).

/* Actions (as move(X,Y) in the paper, they name what they act on) */

prim_action(forward(O)) :- object(O).      % one odometry step toward O
prim_action(back(O)) :- object(O).         % one step away from O
prim_action(look(O)) :- object(O).         % sensing: the quality O is seen as now
prim_action(recalibrate(O)) :- object(O).  % reset the degrees to what was seen
prim_action(grasp(O)) :- object(O).

/* Fluents: the degrees of belief, the main belief, what was seen last,
   and whether the object is held. */

prim_fluent(far(O)) :- object(O).
prim_fluent(near(O)) :- object(O).
prim_fluent(touching(O)) :- object(O).
prim_fluent(believe(O)) :- object(O).
prim_fluent(seen(O)) :- object(O).
rel_fluent(holding(O)) :- object(O).

senses(look(O), seen(O)) :- object(O).

/* Stepping forward: degree flows from far to near while far has any,
   then from near to touching. */

causal_val(forward(O), far(O), V, and(V is far(O) - 0.25, far(O) > 0.0)).
causal_val(forward(O), near(O), V, and(V is near(O) + 0.25, far(O) > 0.0)).
causal_val(forward(O), believe(O), near, and((near(O) + 0.25) > 0.5, far(O) > 0.0)).

causal_val(forward(O), near(O), V, and(V is near(O) - 0.25, and(near(O) > 0.0, neg(far(O) > 0.0)))).
causal_val(forward(O), touching(O), V, and(V is touching(O) + 0.25, and(near(O) > 0.0, neg(far(O) > 0.0)))).
causal_val(forward(O), believe(O), touching, and((touching(O) + 0.25) > 0.5, and(near(O) > 0.0, neg(far(O) > 0.0)))).

/* Stepping back: degree flows from touching to near while touching has
   any, then from near to far; once far is 1 nothing changes. */

causal_val(back(O), touching(O), V, and(V is touching(O) - 0.25, touching(O) > 0.0)).
causal_val(back(O), near(O), V, and(V is near(O) + 0.25, touching(O) > 0.0)).
causal_val(back(O), believe(O), near, and((near(O) + 0.25) > 0.5, touching(O) > 0.0)).

causal_val(back(O), near(O), V, and(V is near(O) - 0.25, and(near(O) > 0.0, neg(touching(O) > 0.0)))).
causal_val(back(O), far(O), V, and(V is far(O) + 0.25, and(near(O) > 0.0, neg(touching(O) > 0.0)))).
causal_val(back(O), believe(O), far, and((far(O) + 0.25) > 0.5, and(near(O) > 0.0, neg(touching(O) > 0.0)))).

/* Recalibrating: the quality seen gets degree 1, the others 0. */

causal_val(recalibrate(O), far(O), 1.0, seen(O) = far).
causal_val(recalibrate(O), far(O), 0.0, and(neg(seen(O) = far), neg(seen(O) = unknown))).
causal_val(recalibrate(O), near(O), 1.0, seen(O) = near).
causal_val(recalibrate(O), near(O), 0.0, and(neg(seen(O) = near), neg(seen(O) = unknown))).
causal_val(recalibrate(O), touching(O), 1.0, seen(O) = touching).
causal_val(recalibrate(O), touching(O), 0.0, and(neg(seen(O) = touching), neg(seen(O) = unknown))).
causal_val(recalibrate(O), believe(O), Q, and(quality(Q), seen(O) = Q)).

causes_true(grasp(O), holding(O), true).

/* Preconditions: the robot steps forward only while it is not certain
   to touch the object, and grasps only when it is. */

poss(forward(O), touching(O) < 1.0).
poss(back(_), true).
poss(look(_), true).
poss(recalibrate(O), neg(seen(O) = unknown)).
poss(grasp(O), and(touching(O) =:= 1.0, neg(holding(O)))).

/* Initially the object is seen far away (nothing sensed yet in this run). */

initially(far(O), 1.0) :- object(O).
initially(near(O), 0.0) :- object(O).
initially(touching(O), 0.0) :- object(O).
initially(believe(O), far) :- object(O).
initially(seen(O), unknown) :- object(O).
initially(holding(O), false) :- object(O).

/* Procedures */

% main: step forward until the robot is certain it touches, then grasp.
proc(main, [while(touching(cup) < 1.0, forward(cup)), grasp(cup)]).

% reach(Q): the shortest walk after which Q is the main belief (its
% degree is then above 0.5); shortest/1 looks ahead, so `run` finds it
% online too (without it, the run commits to one step and stops there).
proc(reach(Q), shortest([star(ndet(forward(cup), back(cup))), ?(believe(cup) = Q)])).

% careful (online only): look before every step and recalibrate on what
% is seen, so that slipping odometry cannot fool the robot.
proc(careful, [look(cup), recalibrate(cup),
               while(touching(cup) < 1.0,
                     [forward(cup), look(cup), recalibrate(cup)]),
               grasp(cup)]).

% Example queries (after qgolog_golog_domain:domain_load('domains/approach.pl', D)):
%   ?- search_program(D, main, [], R).
%   R = found([forward(cup), forward(cup), forward(cup), forward(cup),
%              forward(cup), forward(cup), forward(cup), forward(cup),
%              grasp(cup)], _, _).
%   ?- search_program(D, reach(near), [], R).
%   R = found([forward(cup), forward(cup), forward(cup)], _, _).
