/*  sensing.pl - a doorman who looks before he acts (main interpreter dialect).

    Written for QGolog's IndiGolog test vectors; run under IndiGolog's main
    interpreter with the sensing outcomes of a --sensing file.

    Exercises: senses/2 (look sets door directly), senses/5 (the
    thermometer's reading sets temp directly and hot indirectly, through a
    condition on the outcome), forget/2 (after nap, door is unknown again),
    know/1 and kwhether/1 before and after sensing, fluents without an
    initial value, case/2 on a sensing outcome, and fluents inside an
    action's arguments after sensing.
*/

:- dynamic initially/2.     % no fluent has an initial value

execute(Action, Outcome) :- ask_execute(Action, Outcome).
exog_occurs(_) :- fail.

prim_action(look).
prim_action(read_thermo).
prim_action(nap).
prim_action(say(_)).
poss(look, true).
poss(read_thermo, true).
poss(nap, true).
poss(say(_), true).

fun_fluent(door).       % open or closed; no initial value
fun_fluent(temp).       % degrees; no initial value
fun_fluent(hot).        % yes or no; no initial value
rel_fluent(_) :- fail.
cache(_) :- fail.

senses(look, door).
senses(read_thermo, T, temp, T, true).
senses(read_thermo, T, hot, yes, T > 25).
senses(read_thermo, T, hot, no, T =< 25).
forget(nap, door).

proc(s(door), [look, if(door = open, say(enter), say(knock))]).
proc(s(thermo), [read_thermo, if(hot = yes, say(hot), say(mild)), say(temp)]).
proc(s(know), [ if(know(door), say(known), say(unknown)),
                look,
                if(know(door), say(known), say(unknown)),
                nap,
                if(know(door), say(known), say(unknown)) ]).
proc(s(kwhether), [ if(kwhether(door), say(known), say(unknown)),
                    look,
                    if(kwhether(door), say(known), say(unknown)) ]).
proc(s(case), [look, case(look, [if(open, say(enter)), if(closed, say(knock))]), say(done)]).
