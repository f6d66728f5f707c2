/*  lift.pl - a lift in a ten-storey building, no sensing, no exogenous events.

    Written for QGolog's IndiGolog test vectors; IndiGolog syntax, in the
    dialect both of IndiGolog's interpreters read (prim_fluent/initially/
    causes_val), so it is run under the main and the vanilla interpreter.

    The building is the one of IndiGolog's simple elevator example as its
    README describes it: the cabin starts at floor 3, the call buttons of
    floors 2, 5 and 9 are lit, a served floor's button goes off, and the
    lift parks at floor 1 with the door open.  Three controllers:
      control(basic)  serve the lit floors in the order found, then park
                      (IndiGolog prints 26 actions);
      control(dumb)   spend the fewest moves, choosing without lookahead:
                      the online interpreter commits to a bad choice and
                      gets stuck (no execution);
      control(smart)  the same inside search/1 (IndiGolog prints 24).

    Exercises: prim_action declared by a rule (push-button actions for every
    floor), initially/2 with a rule body calling \+ initially(..), a
    procedure used as a condition (is_below/1, lit/1), pi with an atom
    variable (pi(f, ...)), some/2 with an atom variable, `is` inside a
    causes_val condition, while, if, ndet, search/1, recursion, and the
    environment clauses IndiGolog users put in domain files (execute/2,
    exog_occurs/1), which QGolog must ignore.
*/

:- dynamic lit_initially/1.

execute(Action, Outcome) :- ask_execute(Action, Outcome).
exog_occurs(_) :- fail.

top_floor(10).
storey(F) :- top_floor(T), between(1, T, F).

lit_initially(2).
lit_initially(5).
lit_initially(9).

prim_action(up).
prim_action(down).
prim_action(open).
prim_action(close).
prim_action(off(F)) :- storey(F).

prim_fluent(floor).
prim_fluent(light(F)) :- storey(F).

causes_val(up, floor, G, G is floor + 1).
causes_val(down, floor, G, G is floor - 1).
causes_val(off(F), light(F), off, true).

poss(up, floor < T) :- top_floor(T).
poss(down, floor > 1).
poss(open, true).
poss(close, true).
poss(off(F), and(light(F) = on, floor = F)).

initially(floor, 3).
initially(light(F), on) :- lit_initially(F).
initially(light(F), off) :- storey(F), \+ initially(light(F), on).

% conditions
proc(is_below(F), floor < F).
proc(lit(F), light(F) = on).
proc(some_lit, some(f, lit(f))).

% moving
proc(travel(F), while(neg(floor = F), if(is_below(F), up, down))).
proc(attend(F), [travel(F), open, close, off(F)]).
proc(park, [travel(1), open]).

proc(control(basic),
     [ while(some_lit, pi(f, [?(lit(f)), attend(f)])),
       park ]).

% serve every lit floor within Budget moves, then park
proc(within(Budget),
     ndet([?(neg(some_lit)), ?(Budget >= floor - 1), park],
          pi(f, pi(b, [ ?(lit(f)),
                        ?(b is Budget - abs(floor - f)),
                        ?(b >= 0),
                        attend(f),
                        within(b) ])))).

% the least budget first: 0, 1, 2, ...
proc(fewest_moves(Budget),
     ndet(within(Budget), pi(b, [?(b is Budget + 1), fewest_moves(b)]))).

proc(control(dumb), fewest_moves(0)).
proc(control(smart), search(fewest_moves(0))).
