:- module(qgolog_blocks_online_view,
          [ agent_view/2,               % +Agent, -View
            view_dists/2,               % +View, -Dists
            view_goal_bounds/2,         % +View, -Bounds
            view_after/4,               % +Move, +Outcome, +View0, -View
            view_empty/4,               % +View, +Column, -PEmpty, -PNot
            view_outcomes/3,            % +View, +Column, -Outcomes
            view_quality_outcomes/3,    % +View, +Column, -Outcomes
            view_supports/3,            % +View, +Column, -Outcomes
            view_success/2,             % +View, -P
            others_table/3,             % +View, +Column, -Table
            rest_table/4,               % +View, +Column, +Other, -Rest
            others_table/5,             % +View, +Column, +Other, +Rest, -Table
            column_success/5,           % +View, +Column, +Dist, +Table, -P
            view_gain/4,                % +View, +PNow, +Column, -Gain
            outcomes_gain/6             % +View, +PNow, +Column, +Outcomes, ?Table, -Gain
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The online robot looking ahead: beliefs as count distributions

To value an observation or a probe, the policy (qgolog_blocks_online_agent)
and the probes under noise (qgolog_blocks_online_probe) follow the
beliefs a few actions ahead and ask the robust planner
(qgolog_blocks_robust) for the success probability there.  All they need
of a belief is its count distribution (qgolog_blocks_online_belief:
model_dist/3), so they follow a *view*,

    view(Scale, Model, E, Goal, Bounds, Dists)

one distribution per column (Bounds the goal intervals, `Low-High`),
instead of the agent: the updates below
are those of agent_after/4 and observation_outcomes/3 on the
distributions, without the main beliefs and degrees, which looking
ahead does not use.  `test/test_online_view.pl` checks them against
the agent's updates.

  - a move from F to T that worked: F conditioned on holding a block,
    one taken from it; one put on T.  A failed move: F is empty.
  - an observation seen as q with noise E: under the probability model
    Bayes' rule; under the interval model the uniform distribution over
    the counts that can be seen as q (the interval model's update).

The chance of success of a view is robust_plan_distributions/4's
`p_success`.  Most views differ from a known one in one column only (an
observation's outcome), so the success table of the other columns
(qgolog_blocks_robust:success_table/5) is made once (others_table/3) and
combined with the column that changes (column_success/5).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/qbelief/interval), [ quality_bounds/4 ]).
:- use_module(library(qgolog/qbelief/probability)).
:- use_module(library(qgolog/blocks/robust)).
:- use_module(library(qgolog/blocks/online_belief), [ model_dist/3, replace_nth1/4 ]).

%!  agent_view(+Agent, -View) is det.
%
%   The view of an agent that has seen every column.

agent_view(Agent, view(Scale, Model, E, Goal, Bounds, Dists)) :-
    Agent = agent(Scale, Model, E, _, _, Goal, Beliefs, _, _),
    maplist(model_dist(Model), Beliefs, Dists),
    maplist(goal_bounds(Scale), Goal, Bounds).

goal_bounds(Scale, G, GL-GH) :-
    quality_bounds(Scale, G, GL, GH).

%!  view_dists(+View, -Dists:list) is det.
%
%   The count distribution of each column.

view_dists(view(_, _, _, _, _, Dists), Dists).

%!  view_goal_bounds(+View, -Bounds:list) is det.
%
%   The interval `Low-High` of each column's goal quality.

view_goal_bounds(view(_, _, _, _, Bounds, _), Bounds).

%!  view_empty(+View, +Column:integer, -PEmpty, -PNot) is det.
%
%   PEmpty is the probability that Column holds no block (a take from it
%   fails), PNot = 1 - PEmpty.

view_empty(View, Column, P0, P1) :-
    view_dists(View, Dists),
    nth1(Column, Dists, Dist),
    (   Dist = [0-P0|_]
    ->  true
    ;   P0 = 0
    ),
    P1 is 1 - P0.

%!  view_after(+Move, +Outcome, +View0, -View) is det.
%
%   The view after `move(F, T)` gave Outcome, `ok(true)` (it worked) or
%   `ok(false)` (F was empty), as agent_after/4 changes the beliefs.  A
%   worked move needs a positive count of F possible, a failed one 0.

view_after(move(F, T), ok(Moved), view(S, M, E, G, B, Dists0), view(S, M, E, G, B, Dists)) :-
    nth1(F, Dists0, DF0),
    (   Moved == true
    ->  distribution_take_success(DF0, DF1),
        normalised_distribution(DF1, DF),
        replace_nth1(F, Dists0, DF, Dists1),
        nth1(T, Dists1, DT0),
        distribution_put(DT0, DT),
        replace_nth1(T, Dists1, DT, Dists)
    ;   DF0 = [0-_|_],
        replace_nth1(F, Dists0, [0-1], Dists)
    ).

normalised_distribution(D0, D) :-
    foldl([_-P, S0, S]>>(S is S0 + P), D0, 0, Z),
    Z > 0,
    maplist({Z}/[N-P, N-Q]>>(Q is P rdiv Z), D0, D).

%!  view_outcomes(+View, +Column, -Outcomes:list) is det.
%
%   The outcomes of observing Column with the view's noise:
%   `P-Dist` for every quality seen with positive probability P (in
%   scale order), Dist the column's distribution afterwards, as in
%   observation_outcomes/3.

view_outcomes(view(Scale, Model, E, _, _, Dists), Column, Outcomes) :-
    nth1(Column, Dists, Dist),
    seen_outcomes(Scale, Model, E, Dist, Outcomes).

%!  view_quality_outcomes(+View, +Column, -Outcomes:list) is det.
%
%   As view_outcomes/3 for a noiseless look: learning Column's quality
%   (counts above the top count as the top quality).

view_quality_outcomes(view(Scale, Model, _, _, _, Dists), Column, Outcomes) :-
    nth1(Column, Dists, Dist),
    seen_outcomes(Scale, Model, 0, Dist, Outcomes).

seen_outcomes(Scale, Model, E, Dist, Outcomes) :-
    seen_terms(Scale, E, Dist, Groups),
    findall(PQ-Dist1,
            ( member(_-Terms, Groups),
              posterior(Model, Terms, PQ, Dist1)
            ),
            Outcomes).

%   posterior(+Model, +Terms, -PQ, -Dist): Terms the `N-P*L` of one
%   quality seen; PQ their sum, Dist the distribution afterwards.
posterior(probability, Terms, PQ, Dist) :-
    foldl([_-J, S0, S]>>(S is S0 + J), Terms, 0, PQ),
    maplist({PQ}/[N-J, N-Q]>>(Q is J rdiv PQ), Terms, Dist).
posterior(interval, Terms, PQ, Dist) :-
    Terms = [Low-_|_],
    last(Terms, High-_),
    foldl([_-J, S0, S]>>(S is S0 + J), Terms, 0, PQ),
    uniform_distribution(Low, High, Dist).

%   seen_terms(+Scale, +E, +Dist, -Groups): per quality seen with
%   positive probability (in scale order), `Q-Terms` with Terms the
%   counts N of Dist seen as Q and their joint probability P(N) * P(Q | N)
%   (`N-J`, N ascending).  Without noise a count is seen as its quality
%   (above the top as the top quality), so the groups are Dist cut at
%   the qualities' borders.
seen_terms(Scale, E, Dist, Groups) :-
    (   E =:= 0
    ->  scale_top_count(Scale, Top),
        findall(Q-Terms,
                ( member(q(Q, QL, QH0), Scale.qualities),
                  (   QH0 =:= Top
                  ->  QH = inf
                  ;   QH = QH0
                  ),
                  include({QL, QH}/[N-_]>>( N >= QL, N =< QH ), Dist, Terms),
                  Terms \== []
                ),
                Groups)
    ;   findall(Q-(N-J),
                ( member(N-P, Dist),
                  seen_distribution(Scale, E, N, Seen),
                  member(Q-L, Seen),
                  J is P * L
                ),
                All),
        scale_quality_names(Scale, Names),
        findall(Q-Terms,
                ( member(Q, Names),
                  findall(N-J, member(Q-(N-J), All), Terms),
                  Terms \== []
                ),
                Groups)
    ).

%!  view_supports(+View, +Column, -Outcomes:list) is det.
%
%   As view_outcomes/3, each outcome `P-(Low-High)`: the least and
%   greatest count of the distribution afterwards, without computing it.

view_supports(view(Scale, _, E, _, _, Dists), Column, Outcomes) :-
    nth1(Column, Dists, Dist),
    seen_terms(Scale, E, Dist, Groups),
    findall(PQ-(Low-High),
            ( member(_-Terms, Groups),
              Terms = [Low-_|_],
              foldl([N-J, _-S0, N-S]>>(S is S0 + J), Terms, Low-0, High-PQ)
            ),
            Outcomes).

%!  view_success(+View, -P) is det.
%
%   P is the success probability of the best robust plan in View.

view_success(view(Scale, _, _, Goal, _, Dists), P) :-
    robust_success_probability(Scale, Dists, Goal, P).

%!  others_table(+View, +Column, -Table) is det.
%
%   Table is the success table (success_table/5) of every column of the
%   view but Column, for Column's distribution or any with fewer counts
%   (an observation's outcome): only the sums that Column's net changes
%   with positive probability can bring back to 0 are kept.

others_table(view(Scale, _, _, Goal, Bounds, Dists), Column, Table) :-
    nth1(Column, Dists, Dist, Others),
    nth1(Column, Goal, _, OtherGoals),
    nth1(Column, Bounds, GL-GH),
    Dist = [Low-_|_],
    last(Dist, High-_),
    RLow is GL - High,
    RHigh is GH - Low,
    success_table(Scale, Others, OtherGoals, RLow-RHigh, Table).

%!  rest_table(+View, +Column, +Other, -Rest) is det.
%
%   Rest is the success table (success_table/5) of every column of the
%   view but Column and Other: what stays the same while a probe moves
%   blocks from Column to Other (others_table/5).  It keeps the sums
%   that Column and Other together can bring back to 0 with positive
%   probability, from GL_c + GL_o - H_c - H_o to GH_c + GH_o - L_c - L_o
%   (L..H their supports, GL..GH their goals); a probe only narrows that
%   range: k blocks moved take Other's support up by k and Column's down
%   by at most k.

rest_table(view(Scale, _, _, Goal, Bounds, Dists), Column, Other, Rest) :-
    findall(D-G,
            ( nth1(I, Dists, D),
              I =\= Column,
              I =\= Other,
              nth1(I, Goal, G)
            ),
            Pairs),
    pairs_keys_values(Pairs, Ds, Gs),
    pair_range(Dists, Bounds, Column, Other, Range),
    success_table(Scale, Ds, Gs, Range, Rest).

pair_range(Dists, Bounds, Column, Other, Low-High) :-
    foldl({Dists, Bounds}/[I, L0-H0, L-H]>>(
              nth1(I, Dists, [DL-_|Rest]),
              (   Rest == []
              ->  DH = DL
              ;   last(Rest, DH-_)
              ),
              nth1(I, Bounds, GL-GH),
              L is L0 + GL - DH,
              H is H0 + GH - DL
          ),
          [Column, Other], 0-0, Low-High).

%!  others_table(+View, +Column, +Other, +Rest, -Table) is det.
%
%   As others_table/3, Rest the rest_table/4 of Column and Other (made
%   in a view whose columns but those two were as in View).

others_table(view(Scale, _, _, Goal, Bounds, Dists), Column, Other, Rest, Table) :-
    nth1(Column, Dists, Dist),
    nth1(Column, Bounds, GL-GH),
    Dist = [Low-_|_],
    last(Dist, High-_),
    RLow is GL - High,
    RHigh is GH - Low,
    nth1(Other, Dists, DO),
    nth1(Other, Goal, GO),
    success_table(Scale, [DO], [GO], TO),
    tables_product(TO, Rest, RLow-RHigh, Table).

%!  column_success(+View, +Column, +Dist, +Table, -P) is det.
%
%   P is the success probability of the best robust plan when Column's
%   count has distribution Dist and the other columns have the success
%   table Table (others_table/3).

column_success(view(Scale, _, _, Goal, _, _), Column, Dist, Table, P) :-
    nth1(Column, Goal, G),
    success_table(Scale, [Dist], [G], ColumnTable),
    tables_success_probability(ColumnTable, Table, P).

%!  view_gain(+View, +PNow, +Column, -Gain) is det.
%
%   Gain is the expected success probability of the best plan after
%   observing Column (view_outcomes/3), minus PNow, the success
%   probability in View (view_success/2).

view_gain(View, PNow, Column, Gain) :-
    view_outcomes(View, Column, Outcomes),
    outcomes_gain(View, PNow, Column, Outcomes, _, Gain).

%!  outcomes_gain(+View, +PNow, +Column, +Outcomes, ?Table, -Gain) is det.
%
%   As view_gain/4 with the outcomes of observing Column given, and
%   Table the success table of the columns but Column (others_table/3),
%   made here if unbound and needed: an outcome that changes Column's
%   distribution is valued with it.

outcomes_gain(View, PNow, Column, Outcomes, Table, Gain) :-
    foldl(outcome_value(View, PNow, Column, Table), Outcomes, 0, Expected),
    Gain is Expected - PNow.

outcome_value(View, PNow, Column, Table, PQ-D1, V0, V) :-
    view_dists(View, Dists),
    nth1(Column, Dists, D0),
    (   D0 == D1
    ->  V is V0 + PQ * PNow
    ;   (   var(Table)
        ->  others_table(View, Column, Table)
        ;   true
        ),
        column_success(View, Column, D1, Table, P),
        V is V0 + PQ * P
    ).
