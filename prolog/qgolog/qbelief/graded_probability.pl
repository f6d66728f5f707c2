:- module(qgolog_qbelief_graded_probability,
          [ probability_quantity_clauses/4, % +H, +Body, +Confidence, -Clauses
            probability_effect_clauses/7, % +Id, +Scale, +A, +H, +K, +Cond, -Clauses
            probability_initial_clauses/6, % +Id, +H, +Seen, +Body, +Src, -Clauses
            probability_initial_facts/4, % +Scale, +H, +Seen, -Facts
            probability_goal_term/5,    % +H, +Lo, +Hi, +Confidence, -Term
            probability_sensing_clauses/7 % +Id, +Scale, +A, +H, +E, +Body, -Clauses
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The probability model of graded quantities: a distribution over counts

For a quantity H declared with `graded_model(probability)`
(docs/GRADED.md) the generator qgolog_qbelief_graded calls these
predicates to write the belief fluents of the exact probability model,
the same model as qgolog_qbelief_probability (pd(Dist, Main)) for
blocks:

    belief_distribution(H)   a list Count-P, counts ascending, P exact
                             positive rationals summing to 1
    degree(H, Q)             the mass of Q's interval
    degree_above(H)          the mass above the top of the scale
    belief(H)                the main belief (a quality or `above`)

Seen as Q, H is uniform over Q's interval.  An effect K moves the mass
at every count N to max(0, N+K) (a take from an empty column moves
nothing; counts above the top are possible), so one effect of K is |K|
unit effects of qgolog_qbelief_probability, and for K = +1 / -1 the laws
are exactly probability_put/3 and probability_take/3.  The laws call
the static predicates qgolog_graded_pd_* written by
qgolog_qbelief_graded_exact; the main belief keeps the previous one on
a tie, else the lowest tied quality.

Sensing (`graded_senses(A, H, noise(E))`, qgolog_qbelief_graded_sensing)
is the observation of qgolog_qbelief_probability (probability_observe/5):
Bayesian conditioning of the distribution on seeing Q, the likelihood
of Q from each count that of qgolog_qbelief_noise (E at an interval
border for the neighbouring quality, counts above the top always seen
as the top quality), exact rationals, renormalised; the degrees, the
share above and the main belief (ties go to Q) are recomputed; a quantity with no belief yet
starts from the uniform distribution over 0..top of its scale.  An
observation of probability 0 is an error
(qgolog(graded_inconsistent_observation(H, Q, Support))).

`believed(H, Q)` and `reached(H, Q)` hold when the probability of Q is at
least the domain's confidence C (`graded_confidence(C)`, default 1: the
robot is certain, as in the interval model).
*/

:- use_module(library(lists)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/probability), [uniform_distribution/3]).

%!  probability_quantity_clauses(+H, +Body, +Confidence, -Clauses:list) is det.
%
%   The fluents and conditions of the model for the quantity family H.

probability_quantity_clauses(H, B, Conf, Clauses) :-
    findall(C,
            (   C = (prim_fluent(belief_distribution(H)) :- B)
            ;   C = (prim_fluent(degree_above(H)) :- B)
            ;   C = proc(believed(H, Q1), degree(H, Q1) >= Conf)
            ;   C = proc(reached(H, Q2), degree(H, Q2) >= Conf)
            ),
            Clauses).

%!  probability_effect_clauses(+Id, +Scale, +A, +H, +K:integer, +Cond,
%!                             -Clauses:list) is det.
%
%   The causal laws of `graded_effect(A, H, K, Cond)`, H of family Id on
%   Scale: one per belief fluent.  The top of the mass above the scale
%   is written -1 (no top).

probability_effect_clauses(Id, Scale, A, H, K, Cond, Clauses) :-
    last(Scale.qualities, q(_, _, Top)),
    Above is Top + 1,
    D = belief_distribution(H),
    findall(C,
            (   C = causal_val(A, D, V, and(Cond, qgolog_graded_pd_shift(D, K, V)))
            ;   member(q(N, Lo, Hi), Scale.qualities),
                C = causal_val(A, degree(H, N), V,
                               and(Cond, qgolog_graded_pd_mass(D, K, Lo, Hi, V)))
            ;   C = causal_val(A, degree_above(H), V,
                               and(Cond, qgolog_graded_pd_mass(D, K, Above, -1, V)))
            ;   C = causal_val(A, belief(H), V,
                               and(Cond, qgolog_graded_pd_main(Id, D, K, belief(H), V)))
            ),
            Clauses).

%!  probability_initial_clauses(+Id, +H, +Seen, +Body, +Src, -Clauses:list) is det.
%
%   The initial values of the model's own fluents for
%   `graded_initially(H, Seen) :- Body`: uniform over Seen's interval.

probability_initial_clauses(Id, H, Seen, Body, Src, Clauses) :-
    findall(C,
            (   C = (initially(belief_distribution(H), Dist) :-
                        Body,
                        qgolog_graded_seen(Id, H, Seen, Src, Lo, Hi),
                        qgolog_graded_uniform(Lo, Hi, Dist))
            ;   C = (initially(degree_above(H), 0) :- Body)
            ),
            Clauses).

%!  probability_initial_facts(+Scale, +H, +Seen, -Facts:list) is det.
%
%   The same for a ground `graded_initially(H, Seen)` fact: initial
%   values as facts.

probability_initial_facts(Scale, H, Seen, [ initially(belief_distribution(H), Dist),
                                            initially(degree_above(H), 0) ]) :-
    scale_quality_interval(Scale, Seen, Lo, Hi),
    uniform_distribution(Lo, Hi, Dist).

%!  probability_goal_term(+H, +Lo, +Hi, +Confidence, -Term) is det.
%
%   The term of the search bound for the goal that Q (Lo..Hi) have
%   probability >= Confidence.  With Confidence 1 the whole support
%   must lie in Lo..Hi; below 1 some of it must.

probability_goal_term(H, Lo, Hi, Conf, d(belief_distribution(H), Lo, Hi, Whole)) :-
    (   Conf =:= 1
    ->  Whole = 1
    ;   Whole = 0
    ).

%!  probability_sensing_clauses(+Id, +Scale, +A, +H, +E, +Body, -Clauses:list) is det.
%
%   The senses/5 clauses of `graded_senses(A, H, noise(E))` for H of
%   family Id on Scale (Body as for interval_sensing_clauses/7 of
%   qgolog_qbelief_graded_interval): one per belief fluent, each
%   conditioning the distribution (after the action's causal laws) on
%   the sensed quality; a quantity with no belief yet (no
%   graded_initially/2) is conditioned from the uniform prior over
%   0..top of its scale.

probability_sensing_clauses(Id, Scale, A, H, E, Body, Clauses) :-
    last(Scale.qualities, q(_, _, Top)),
    Above is Top + 1,
    Span = qgolog_graded_seen_span(Id, Q, E, J, _, _),
    Seen = or(and(know(belief_distribution(H)),
                  qgolog_graded_pd_seen(Id, H, J, E, belief_distribution(H), D)),
              and(neg(know(belief_distribution(H))),
                  and(qgolog_graded_uniform(0, Top, D0),
                      qgolog_graded_pd_seen(Id, H, J, E, D0, D)))),
    findall(C,
            (   (   F = belief_distribution(H),
                    Cond = and(Seen, V = D)
                ;   member(q(N, Lo, Hi), Scale.qualities),
                    F = degree(H, N),
                    Cond = and(Seen, qgolog_graded_pd_mass(D, 0, Lo, Hi, V))
                ;   F = degree_above(H),
                    Cond = and(Seen, qgolog_graded_pd_mass(D, 0, Above, -1, V))
                ;   F = belief(H),
                    Cond = and(Seen, qgolog_graded_pd_seen_main(Id, J, D, V))
                ),
                C = (senses(A, Q, F, V, Cond) :- Body, Span)
            ),
            Clauses).

