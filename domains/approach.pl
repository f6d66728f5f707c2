/*  Approaching an object: a second graded-belief domain of QGolog.

    The paper's future work names "the qualitative representation of
    moving objects".  Here a robot approaches an object whose distance,
    counted in odometry steps, it sees only as touching / near / far:

        touching  0        near  1-4        far  5-8

    The distance is a graded quantity (docs/GRADED.md): its degrees of
    belief, its main belief and their causal laws are generated from the
    scale, exactly the paper's triangular model with granularity 4.  Seen
    far, the robot believes far with degree 1 (the prototype, 8 steps);
    every step forward moves a quarter of a degree towards touching,
    every step back the other way (belief saturates at far).

    look(O) senses the distance as a quality (graded_senses): the belief
    is reset to the prototype of the quality seen.  Offline the results
    of look are unknown and change no belief, so careful is meant to run
    online:

    Run it:   bin/qgolog run domains/approach.pl --proc main
              bin/qgolog run domains/approach.pl --proc 'reach(near)'
              bin/qgolog online --domain domains/approach.pl --proc careful \
                                --true 'distance(cup)=6' --slip 0.3
*/

object(cup).

prim_action(forward(O)) :- object(O).      % one odometry step toward O
prim_action(back(O)) :- object(O).         % one step away from O
prim_action(look(O)) :- object(O).         % sensing: the quality O is seen as
prim_action(grasp(O)) :- object(O).

/* The hidden distance, seen through its own scale. */
graded(distance(O), scale([q(touching, 0, 0), q(near, 1, 4), q(far, 5, 8)])) :-
    object(O).

graded_effect(forward(O), distance(O), -1).
graded_effect(back(O), distance(O), +1).

graded_senses(look(O), distance(O)).

graded_initially(distance(O), far) :- object(O).

rel_fluent(holding(O)) :- object(O).
initially(holding(O), false) :- object(O).
causes_true(grasp(O), holding(O), true).

/* Preconditions, on beliefs: step forward only while not certain to
   touch, grasp only when certain. */
poss(forward(O), degree(distance(O), touching) < 1).
poss(back(_), true).
poss(look(_), true).
poss(grasp(O), and(degree(distance(O), touching) =:= 1, neg(holding(O)))).

/* Procedures */

% main: step forward until certain to touch, then grasp (open loop).
proc(main, [while(degree(distance(cup), touching) < 1, forward(cup)),
            grasp(cup)]).

% reach(Q): the shortest walk after which Q is the main belief.
proc(reach(Q), shortest([star(ndet(forward(cup), back(cup))),
                         ?(believed(distance(cup), Q))])).

% careful (online only): look first and after every step, so that
% slipping wheels cannot fool the robot.
proc(careful, [look(cup),
               while(degree(distance(cup), touching) < 1,
                     [forward(cup), look(cup)]),
               grasp(cup)]).

% Example queries (after qgolog_golog_domain:domain_load('domains/approach.pl', D)):
%   ?- search_program(D, main, [], R).
%   R = found([forward(cup), forward(cup), forward(cup), forward(cup),
%              forward(cup), forward(cup), forward(cup), forward(cup),
%              grasp(cup)], _, _).
%   ?- search_program(D, reach(near), [], R).
%   R = found([forward(cup), forward(cup), forward(cup)], _, _).
