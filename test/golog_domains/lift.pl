/*  A lift domain written the way IndiGolog users write their domain
    files (with an environment interface, directives, rules calling the
    declarations, procedures used as conditions and atom variables),
    for test/test_golog_language.pl.  Written for QGolog; not taken from
    IndiGolog's examples.
*/

:- dynamic stop_at/1.
:- discontiguous proc/2.
:- use_module(library(lists)).
:- style_check(-singleton).

% interface to the outside world (ignored by QGolog, with a note)
execute(A, SR) :- ask_execute(A, SR).
exog_occurs(_) :- fail.

top(6).
level(N) :- top(T), between(1, T, N).

prim_action(up).
prim_action(down).
prim_action(ring).
prim_action(clear(N)) :- level(N).
prim_action(look(N)) :- level(N).
prim_action(A) :- exog_action(A).
exog_action(call_at(N)) :- level(N).

prim_fluent(at).
prim_fluent(button(N)) :- level(N).
rel_fluent(alarm).
prim_fluent(weight).            % unknown until sensed

causes_val(up, at, N, N is at + 1).
causes_val(down, at, N, N is at - 1).
causes_val(clear(N), button(N), off, true).
causes_val(call_at(N), button(N), on, true).
causes_true(ring, alarm, weight > 500).
forget(up, weight).

senses(look(N), button(N)).

poss(up, neg(at = T)) :- top(T).
poss(down, neg(at = 1)).
poss(clear(N), and(at = N, button(N) = on)).
poss(ring, true).
poss(look(_), true).

initially(at, 2).
initially(button(N), on) :- member(N, [3, 5]).
initially(button(N), off) :- level(N), \+ initially(button(N), on).
initially(alarm, false).

proc(below(N), at < N).
proc(above(N), at > N).
proc(waiting(N), button(N) = on).

proc(go(N), while(neg(at = N), if(below(N), up, down))).
proc(serve(N), [go(N), clear(N)]).
proc(serve_one, pi(n, [?(waiting(n)), serve(n)])).
proc(control, [while(some(n, button(n) = on), serve_one), go(1)]).
proc(broken, [go(1), fly]).

main :- indigolog(control).
