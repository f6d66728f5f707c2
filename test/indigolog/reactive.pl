/*  reactive.pl - a ConGolog room-service robot driven by exogenous events.

    Written for QGolog's IndiGolog test vectors; IndiGolog syntax in the
    dialect both interpreters read.  Run with an --exog file of lines
    `after(N, Action).` (the exogenous Action happens after the Nth
    executed action).

    Exercises: exog_action/1 declared by a rule, prim_action(A) :-
    exog_action(A) (a rule body calling the domain's own declaration),
    causes_val on exogenous actions, prioritized_interrupts/1 with
    interrupt/2 and interrupt/3 (an atom variable), an interrupt body that
    is a sequence (preempted between its steps by higher priorities), the
    interrupts stopping when every one is blocked (stop_interrupts; the
    vanilla interpreter prints start_interrupts and stop_interrupts, the
    main one does not), and sim/1.
*/

execute(Action, Outcome) :- ask_execute(Action, Outcome).
exog_occurs(_) :- fail.

room(R) :- between(1, 3, R).

exog_action(request(R)) :- room(R).
exog_action(fire).
exog_action(heatwave).

prim_action(goto(R)) :- room(R).
prim_action(deliver(R)) :- room(R).
prim_action(extinguish).
prim_action(cool).
prim_action(A) :- exog_action(A).

prim_fluent(at).
prim_fluent(wanted(R)) :- room(R).
prim_fluent(burning).
prim_fluent(temp).

initially(at, 1).
initially(wanted(R), no) :- room(R).
initially(burning, no).
initially(temp, ok).

causes_val(request(R), wanted(R), yes, true).
causes_val(deliver(R), wanted(R), no, true).
causes_val(goto(R), at, R, true).
causes_val(fire, burning, yes, true).
causes_val(extinguish, burning, no, true).
causes_val(heatwave, temp, hot, true).
causes_val(cool, temp, ok, true).

poss(goto(R), neg(at = R)).
poss(deliver(R), and(at = R, wanted(R) = yes)).
poss(extinguish, burning = yes).
poss(cool, temp = hot).
poss(A, true) :- exog_action(A).

proc(control(robot),
     prioritized_interrupts(
         [ interrupt(burning = yes, extinguish),
           interrupt(temp = hot, cool),
           interrupt(r, wanted(r) = yes, [goto(r), deliver(r)]),
           interrupt(neg(at = 1), goto(1))
         ])).

% sim/1: an exogenous action the program supposes; the online main
% interpreter drops it from the history, so the test after it fails
proc(control(suppose), [sim(fire), ?(burning = yes), extinguish]).

% an interrupt whose body ends all interrupts: the robot paces between
% rooms 1 and 2 until a fire, puts it out and stops
proc(control(until_fire),
     prioritized_interrupts(
         [ interrupt(burning = yes, [extinguish, stop_interrupts]),
           interrupt(at = 1, goto(2)),
           interrupt(at = 2, goto(1))
         ])).

% search/1 then follows its plan; an exogenous event that takes the run off
% the planned path makes it plan again from where it is, for what is left
proc(control(replan), [search([goto(2), ?(burning = no), deliver(2)]), goto(1)]).
proc(control(replan_ok), [search([goto(2), deliver(2)]), goto(1)]).
