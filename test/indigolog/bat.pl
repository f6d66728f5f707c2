/*  bat.pl - a painter, in the main interpreter's dialect (eval/eval_bat.pl).

    Written for QGolog's IndiGolog test vectors; run under IndiGolog's main
    interpreter only (the vanilla one knows neither fun_fluent nor
    rel_fluent).

    Exercises: fun_fluent and rel_fluent declared by rules, cache/1,
    causes_val/4, causes_true/3, causes_false/3, a fluent without an initial
    value (unknown until an action sets it: know/1), initially/2 for a
    relational fluent with a rule body calling \+ initially(..), a sort
    (items/1) used by pi((V, Sort), ..) and some((V, Sort), ..), done/1,
    fluents inside an action's arguments, prim_action declared by a rule
    over the sort, poss with neg/and, all/2 over a sort.
*/

execute(Action, Outcome) :- ask_execute(Action, Outcome).
exog_occurs(_) :- fail.

items([chair, table, door]).
colours([red, green, blue]).
item(P) :- items(L), member(P, L).
colour(C) :- colours(L), member(C, L).

prim_action(take(C)) :- colour(C).
prim_action(paint(P, C)) :- item(P), colour(C).
prim_action(strip(P)) :- item(P).
prim_action(say(_)).

rel_fluent(painted(P)) :- item(P).
fun_fluent(colour_of(P)) :- item(P).
fun_fluent(brush).

cache(colour_of(_)).
cache(painted(_)).

causes_val(take(C), brush, C, true).
causes_true(paint(P, _), painted(P), true).
causes_val(paint(P, C), colour_of(P), C, true).
causes_false(strip(P), painted(P), true).
causes_val(strip(P), colour_of(P), none, true).

poss(take(_), true).
poss(paint(P, C), and(neg(painted(P)), brush = C)).
poss(strip(P), painted(P)).
poss(say(_), true).

initially(brush, none).
initially(painted(door), true).
initially(painted(P), false) :- item(P), \+ initially(painted(P), true).
initially(colour_of(door), white).
% colour_of(chair) and colour_of(table) have no initial value

proc(q(rel), [ if(painted(door), say(door_done), say(door_todo)),
               take(red), paint(chair, red),
               if(painted(chair), say(chair_done), say(chair_todo)) ]).
proc(q(causes_false), [strip(door), if(neg(painted(door)), say(stripped), say(still))]).
proc(q(unknown), [ if(know(colour_of(chair)), say(known), say(unknown)),
                   take(blue), paint(chair, blue),
                   if(know(colour_of(chair)), say(known), say(unknown)),
                   say(colour_of(chair)) ]).
proc(q(some_sort), [ if(some((p, items), neg(painted(p))), say(work_left), say(all_done)),
                     take(red), paint(chair, red), paint(table, red),
                     if(some((p, items), neg(painted(p))), say(work_left), say(all_done)) ]).
proc(q(pi_sort), pi((p, items), [?(neg(painted(p))), take(green), paint(p, green), say(p)])).
proc(q(done), [take(red), if(done(take(red)), say(yes), say(no)),
               if(done(take(blue)), say(yes), say(no))]).
proc(q(cache), [ take(red), paint(table, red),
                 if(colour_of(table) = red, say(red), say(other)),
                 strip(table),
                 if(colour_of(table) = red, say(red), say(other)),
                 say(colour_of(table)) ]).
proc(q(all_sort), if(all((p, items), painted(p)), say(all), say(not_all))).
