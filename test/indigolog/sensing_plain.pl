/*  sensing_plain.pl - sensing in the dialect both IndiGolog interpreters read.

    Written for QGolog's IndiGolog test vectors; run under the main and the
    vanilla interpreter with a --sensing file.

    Exercises: senses/2 on a prim_fluent without an initial value, the
    outcome deciding an if, a while that senses until the outcome says stop
    (one outcome per sensing action, in order), and a sensed value used as
    a test.
*/

:- dynamic initially/2.     % no fluent has an initial value

execute(Action, Outcome) :- ask_execute(Action, Outcome).
exog_occurs(_) :- fail.

prim_action(look).
prim_action(knock).
prim_action(enter).
poss(look, true).
poss(knock, door = closed).
poss(enter, door = open).

prim_fluent(door).      % no initial value: unknown until looked at

senses(look, door).

proc(once, [look, if(door = open, enter, knock)]).
proc(until_open, [look, while(neg(door = open), [knock, look]), enter]).
