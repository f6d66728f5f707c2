:- module(qgolog_qbelief_graded_interval,
          [ interval_quantity_clauses/3, % +H, +Body, -Clauses
            interval_effect_clauses/7,  % +Id, +Scale, +A, +H, +K, +Cond, -Clauses
            interval_initial_clauses/6, % +Id, +H, +Seen, +Body, +Src, -Clauses
            interval_initial_facts/4,   % +Scale, +H, +Seen, -Facts
            interval_goal_term/4,       % +H, +Lo, +Hi, -Term
            interval_sensing_clauses/7  % +Id, +Scale, +A, +H, +E, +Body, -Clauses
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The interval model of graded quantities: the counts still possible

For a quantity H declared with `graded_model(interval)` (docs/GRADED.md)
the generator qgolog_qbelief_graded calls these predicates to write the
belief fluents of the exact interval model, the same model as
qgolog_qbelief_interval (iv(Low, High, Main)) for blocks:

    belief_low(H), belief_high(H)   the counts still possible, Low..High
    degree(H, Q)                    the share of Low..High inside Q
    degree_above(H)                 the share above the top of the scale
    belief(H)                       the main belief (a quality or `above`)

Seen as Q, H is Q's whole interval.  An effect K moves every possible
count N to max(0, N+K): puts are unbounded upwards (counts above the top
of the scale belong to no quality: degree_above), a take from an empty
column moves nothing.  So one effect of K is |K| unit effects of
qgolog_qbelief_interval, and for K = +1 / -1 the laws are exactly
interval_put/3 and interval_take/3.  The degree laws call
qgolog_graded_iv_share/5, the main belief qgolog_graded_iv_main/5 (both
written by qgolog_qbelief_graded_exact, so that a law's condition stays
small on a large scale): the largest degree, ties keeping the previous
main belief when tied, else the lowest tied quality.

Sensing (`graded_senses(A, H, noise(E))`, qgolog_qbelief_graded_sensing)
is the observation of qgolog_qbelief_interval (interval_observe/5):
seeing Q keeps the possible counts that can be seen as Q -- Q's
interval, widened by one count at each border with a neighbour when
E > 0, unbounded upwards when Q is the top quality (counts above the
top are seen as it) -- and the main belief goes to Q on a tie; a
quantity with no belief yet starts from 0..top of its scale.  An
observation no possible count can give is an error
(qgolog(graded_inconsistent_observation(H, Q, Counts))).

`believed(H, Q)` and `reached(H, Q)` hold when the whole interval lies
inside Q (its degree is 1): the robot is certain.
*/

:- use_module(library(lists)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/graded_exact)).

%!  interval_quantity_clauses(+H, +Body, -Clauses:list) is det.
%
%   The fluents and conditions of the model for the quantity family H
%   (its instances are the solutions of Body).

interval_quantity_clauses(H, B, Clauses) :-
    findall(C,
            (   C = (prim_fluent(belief_low(H)) :- B)
            ;   C = (prim_fluent(belief_high(H)) :- B)
            ;   C = (prim_fluent(degree_above(H)) :- B)
            ;   C = proc(believed(H, Q1), degree(H, Q1) >= 1)
            ;   C = proc(reached(H, Q2), degree(H, Q2) >= 1)
            ),
            Clauses).

%!  interval_effect_clauses(+Id, +Scale, +A, +H, +K:integer, +Cond,
%!                          -Clauses:list) is det.
%
%   The causal laws of `graded_effect(A, H, K, Cond)`, H of family Id on
%   Scale: one per belief fluent.

interval_effect_clauses(Id, Scale, A, H, K, Cond, Clauses) :-
    exact_shifted(K, belief_low(H), L),
    exact_shifted(K, belief_high(H), U),
    last(Scale.qualities, q(_, _, Top)),
    Above is Top + 1,
    findall(C,
            (   C = causal_val(A, belief_low(H), V, and(Cond, V is L))
            ;   C = causal_val(A, belief_high(H), V, and(Cond, V is U))
            ;   member(q(N, Lo, Hi), Scale.qualities),
                C = causal_val(A, degree(H, N), V,
                               and(Cond, qgolog_graded_iv_share(L, U, Lo, Hi, V)))
            ;   C = causal_val(A, degree_above(H), V,
                               and(Cond, V is max(0, U - max(L, Above) + 1)
                                              rdiv (U - L + 1)))
            ;   C = causal_val(A, belief(H), V,
                               and(Cond, qgolog_graded_iv_main(Id, L, U, belief(H), V)))
            ),
            Clauses).

%!  interval_initial_clauses(+Id, +H, +Seen, +Body, +Src, -Clauses:list) is det.
%
%   The initial values of the model's own fluents for
%   `graded_initially(H, Seen) :- Body` (the degrees and the main belief
%   are written by qgolog_qbelief_graded for every model).

interval_initial_clauses(Id, H, Seen, Body, Src, Clauses) :-
    findall(C,
            (   C = (initially(belief_low(H), Lo) :-
                        Body, qgolog_graded_seen(Id, H, Seen, Src, Lo, _))
            ;   C = (initially(belief_high(H), Hi) :-
                        Body, qgolog_graded_seen(Id, H, Seen, Src, _, Hi))
            ;   C = (initially(degree_above(H), 0) :- Body)
            ),
            Clauses).

%!  interval_initial_facts(+Scale, +H, +Seen, -Facts:list) is det.
%
%   The same for a ground `graded_initially(H, Seen)` fact: initial
%   values as facts.

interval_initial_facts(Scale, H, Seen, [ initially(belief_low(H), Lo),
                                         initially(belief_high(H), Hi),
                                         initially(degree_above(H), 0) ]) :-
    scale_quality_interval(Scale, Seen, Lo, Hi).

%!  interval_goal_term(+H, +Lo, +Hi, -Term) is det.
%
%   The term of the search bound (qgolog_qbelief_graded) for the goal
%   that H be inside Lo..Hi: its highest possible count must come down
%   to Hi, its lowest up to Lo.

interval_goal_term(H, Lo, Hi, g(belief_high(H), belief_low(H), Lo, Hi)).

%!  interval_sensing_clauses(+Id, +Scale, +A, +H, +E, +Body, -Clauses:list) is det.
%
%   The senses/5 clauses of `graded_senses(A, H, noise(E))` for H of
%   family Id on Scale, Body the conjunction of the declaration's and
%   the quantity's bodies: one per belief fluent.  The clause body finds
%   the sensed quality (the outcome; no clause applies to an outcome
%   that is no quality of the scale), the condition computes the new
%   interval L..U from the fluents (after the action's causal laws).  A
%   quantity with no belief yet (no graded_initially/2) is sensed from
%   the prior 0..top of its scale (as the blocks robot's unknown column,
%   and as the simulated world draws its truth).

interval_sensing_clauses(Id, Scale, A, H, E, Body, Clauses) :-
    last(Scale.qualities, q(_, _, Top)),
    Above is Top + 1,
    Span = qgolog_graded_seen_span(Id, Q, E, J, SLo, SHi),
    Seen = or(and(know(belief_low(H)),
                  qgolog_graded_iv_seen(Id, H, J, SLo, SHi,
                                        belief_low(H), belief_high(H), L, U)),
              and(neg(know(belief_low(H))),
                  qgolog_graded_iv_seen(Id, H, J, SLo, SHi, 0, Top, L, U))),
    findall(C,
            (   (   F = belief_low(H),
                    Cond = and(Seen, V = L)
                ;   F = belief_high(H),
                    Cond = and(Seen, V = U)
                ;   member(q(N, Lo, Hi), Scale.qualities),
                    F = degree(H, N),
                    Cond = and(Seen, V is max(0, min(U, Hi) - max(L, Lo) + 1)
                                          rdiv (U - L + 1))
                ;   F = degree_above(H),
                    Cond = and(Seen, V is max(0, U - max(L, Above) + 1)
                                          rdiv (U - L + 1))
                ;   F = belief(H),
                    Cond = and(Seen, qgolog_graded_iv_seen_main(Id, J, L, U, V))
                ),
                C = (senses(A, Q, F, V, Cond) :- Body, Span)
            ),
            Clauses).

