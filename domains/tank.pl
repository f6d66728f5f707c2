/*  A water tank with two graded quantities on two scales: QGolog's third
    graded-belief domain (docs/GRADED.md).

    The robot controls a tank through a pump (one unit of cold water in),
    a drain (one unit out) and a heater (one step warmer, and only when
    there is water to heat).  It never sees the true amounts, only
    qualities:

        level(T)   empty 0    low 1-3     half 4-6    full 7-9     (G = 3)
        temp(T)    cold 0     cool 1-2    warm 3-4    hot 5-6      (G = 2)

    temp(T) counts steps of warmth above the tap water's, so a unit of
    cold water pumped in cools the tank by one step.  Its two sensors: a
    float gauge that, at an interval border, reads the neighbouring
    quality one time in ten, and an exact thermometer.

    Run it:   bin/qgolog run domains/tank.pl                    (offline plan)
              bin/qgolog online --domain domains/tank.pl --proc control \
                                --true 'level(tank)=3,temp(tank)=0' --seed 1
*/

tank(tank).

prim_action(fill(T)) :- tank(T).
prim_action(drain(T)) :- tank(T).
prim_action(heat(T)) :- tank(T).
prim_action(read_level(T)) :- tank(T).
prim_action(read_temp(T)) :- tank(T).

graded(level(T), scale([q(empty, 0, 0), q(low, 1, 3), q(half, 4, 6), q(full, 7, 9)])) :-
    tank(T).
graded(temp(T), scale([q(cold, 0, 0), q(cool, 1, 2), q(warm, 3, 4), q(hot, 5, 6)])) :-
    tank(T).

graded_effect(fill(T), level(T), +1).
graded_effect(fill(T), temp(T), -1).
graded_effect(drain(T), level(T), -1).
graded_effect(heat(T), temp(T), +1, neg(believed(level(T), empty))).

graded_senses(read_level(T), level(T), noise(0.1)).
graded_senses(read_temp(T), temp(T)).

/* Preconditions, on beliefs: no pumping into a tank believed full, no
   draining one believed empty. */
poss(fill(T), neg(believed(level(T), full))).
poss(drain(T), neg(believed(level(T), empty))).
poss(heat(_), true).
poss(read_level(_), true).
poss(read_temp(_), true).

/* What the robot sees at the start, and the goal: half full and warm. */
graded_initially(level(tank), low).
graded_initially(temp(tank), cold).

graded_goal(level(tank), half).
graded_goal(temp(tank), warm).

/* Procedures */

% plan: the shortest plan, from the beliefs alone.
proc(plan, shortest([star(ndet(fill(tank), ndet(drain(tank), heat(tank)))),
                     ?(graded_goals)],
                    N^graded_steps_needed(N))).

% main = plan (what `qgolog run` runs by default).
proc(main, plan).

% control (online): read both gauges, plan, act on the plan, read again,
% and plan again until the goal is believed.
proc(control, [read_level(tank), read_temp(tank),
               while(neg(graded_goals),
                     [plan, read_level(tank), read_temp(tank)])]).

% Example queries (after qgolog_golog_domain:domain_load('domains/tank.pl', D)):
%   ?- search_program(D, plan, [], R).
%   R = found([fill(tank), fill(tank), heat(tank), heat(tank), heat(tank),
%              heat(tank)], _, _).
