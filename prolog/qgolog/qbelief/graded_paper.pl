:- module(qgolog_qbelief_graded_paper,
          [ paper_quantity_clauses/6,   % +G, +Id, +H, +Body, +Names, -Clauses
            paper_effect_clauses/7,     % +Id, +Scale, +A, +H, +K, +Cond, -Clauses
            paper_initial_clauses/5,    % +Id, +H, +Seen, +Body, -Clauses
            paper_initial_facts/5,      % +G, +Scale, +H, +Seen, -Facts
            paper_goal_term/5           % +G, +Scale, +H, +Q, -Term
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The paper's model of graded quantities: triangular degrees

For a quantity H of the paper model (the default, docs/GRADED.md), on a
scale with a zero {0} and then qualities of width G, the generator
qgolog_qbelief_graded calls these predicates to write

    belief_position(H)   the position P of the belief, in steps of 1/G
    degree(H, Qk)        max(0, 1 - |P - G*k| / G), exact rationals
    belief(H)            the main belief: the quality of largest degree,
                         on a tie (0.5 / 0.5) its previous value

Seen as the j-th quality, P = G*j.  An effect K moves P to
max(0, min(G*n, P + K)): belief saturates at the top prototype and at
zero.  The law for `belief(H) = Qk` fires when 2*|P - G*k| < G, so no
law fires on a tie and the main belief keeps its value (the frame rule).
For K = +1 / -1 these are the paper's Fig. 8 laws.  `believed(H, Q)` is
`belief(H) = Q`; `reached(H, Q)` the paper's strict goal test
`degree(H, Q) > 0.5`.

The laws call three static predicates written once per quantity family
(number Id, granularity G and top index n baked in), so that each law's
condition stays small however large the scale (a domain of 100
quantities on a 100-quality scale has about 20,000 laws, each checked
when the domain loads):

    qgolog_graded_position(Id, P0, K, P)   P = max(0, min(G*n, P0 + K))
    qgolog_graded_degree(Id, P0, K, k, D)  the degree of Qk after K
    qgolog_graded_main(Id, P0, K, Q)       the quality whose degree is
                                           above 0.5 after K; fails on a tie

One effect writes one law for the position, one per degree and one for
the main belief (its value bound by qgolog_graded_main/4, so no law
fires on a tie).
*/

:- use_module(library(lists)).
:- use_module(library(qgolog/qbelief/scale)).

%!  paper_quantity_clauses(+G, +Id, +H, +Body, +Names, -Clauses:list) is det.
%
%   The model's own fluents and conditions of the quantity family H
%   (number Id, qualities Names, granularity G).

paper_quantity_clauses(G, Id, H, B, Names, Clauses) :-
    length(Names, N),
    Top is N - 1,
    GTop is G*Top,
    findall(C,
            (   C = (prim_fluent(belief_position(H)) :- B)
            ;   C = qgolog_graded_scale(Id, G, Top, Names)
            ;   C = proc(believed(H, Q1), belief(H) = Q1)
            ;   C = proc(reached(H, Q2), degree(H, Q2) > 0.5)
            ;   C = (qgolog_graded_position(Id, P0, K, P) :-
                        P is max(0, min(GTop, P0 + K)))
            ;   C = (qgolog_graded_degree(Id, P0, K, I, D) :-
                        P is max(0, min(GTop, P0 + K)),
                        D is max(0, G - abs(P - G*I)) rdiv G)
            ;   C = (qgolog_graded_main(Id, P0, K, Q) :-
                        P is max(0, min(GTop, P0 + K)),
                        J is P // G,
                        R is P - G*J,
                        (   2*R < G
                        ->  nth0(J, Names, Q)
                        ;   2*R > G
                        ->  J1 is J + 1,
                            nth0(J1, Names, Q)
                        ))
            ),
            Clauses).

%!  paper_effect_clauses(+Id, +Scale, +A, +H, +K:integer, +Cond,
%!                       -Clauses:list) is det.
%
%   The causal laws of `graded_effect(A, H, K, Cond)`, H of family Id:
%   the position, one per degree, one for the main belief.

paper_effect_clauses(Id, Scale, A, H, K, Cond, Clauses) :-
    scale_quality_names(Scale, Names),
    P0 = belief_position(H),
    findall(C,
            (   C = causal_val(A, P0, V, and(Cond, qgolog_graded_position(Id, P0, K, V)))
            ;   nth0(I, Names, Qk),
                C = causal_val(A, degree(H, Qk), V,
                               and(Cond, qgolog_graded_degree(Id, P0, K, I, V)))
            ;   C = causal_val(A, belief(H), V,
                               and(Cond, qgolog_graded_main(Id, P0, K, V)))
            ),
            Clauses).

%!  paper_initial_clauses(+Id, +H, +Seen, +Body, -Clauses:list) is det.
%
%   The initial position for `graded_initially(H, Seen) :- Body` (the
%   degrees and the main belief are written for every model).

paper_initial_clauses(Id, H, Seen, Body,
                      [ (initially(belief_position(H), P) :-
                            Body,
                            qgolog_graded_scale(Id, G, _, Names),
                            nth0(J, Names, Seen),
                            P is G*J) ]).

%!  paper_initial_facts(+G, +Scale, +H, +Seen, -Facts:list) is det.
%
%   The same for a ground `graded_initially(H, Seen)` fact.

paper_initial_facts(G, Scale, H, Seen, [initially(belief_position(H), P)]) :-
    scale_quality_index(Scale, Seen, J),
    P is G*J.

%!  paper_goal_term(+G, +Scale, +H, +Q, -Term) is det.
%
%   The term of the search bound for the goal that H reach Q: the
%   position must come into Lo..Hi, where Q's degree is above 0.5
%   (clipped to the scale).

paper_goal_term(G, Scale, H, Q, g(P, P, Lo, Hi)) :-
    P = belief_position(H),
    scale_quality_names(Scale, Names),
    nth0(J, Names, Q),
    length(Names, N),
    Top is N - 1,
    Lo is max(0, G*J - (G-1)//2),
    Hi is min(G*Top, G*J + (G-1)//2).
