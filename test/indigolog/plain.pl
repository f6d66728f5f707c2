/*  plain.pl - a thermostat in plain Golog, nothing IndiGolog-specific.

    Written for QGolog's IndiGolog test vectors; the dialect both IndiGolog
    interpreters read, with no environment clauses, only ground
    declarations and only sequence, ?, if, while and procedures with
    arguments: what QGolog ran before issue 10.

    Exercises: prim_fluent/initially/causes_val with `is`, poss with
    neg/and, while and if over a procedure's argument, recursion through a
    procedure with an argument, the end of a run as a failed test.
*/

prim_action(warm).
prim_action(cool).
prim_action(beep).

prim_fluent(temp).
prim_fluent(beeped).

initially(temp, 18).
initially(beeped, no).

causes_val(warm, temp, T, T is temp + 1).
causes_val(cool, temp, T, T is temp - 1).
causes_val(beep, beeped, yes, true).

poss(warm, temp < 25).
poss(cool, temp > 15).
poss(beep, neg(beeped = yes)).

proc(set_to(T), while(neg(temp = T), if(temp < T, warm, cool))).
proc(steps_to(T), if(temp = T, beep, [if(temp < T, warm, cool), steps_to(T)])).

proc(main, [set_to(21), beep, set_to(19)]).
proc(recursive, [steps_to(16), ?(temp = 16)]).
proc(stuck, [set_to(20), beep, beep]).
proc(nothing, []).      % start-up time in bench/bench_indigolog.pl
