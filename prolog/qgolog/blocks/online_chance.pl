:- module(qgolog_blocks_online_chance,
          [ beliefs_success/2,          % +Agent, -P
            others_table/3,             % +Agent, +Column, -Table
            column_success/5            % +Agent, +Column, +Dist, +Table, -P
          ]).

/** <module> The online robot's chance of success, for looking ahead

The policy (qgolog_blocks_online_agent) and the probes under noise
(qgolog_blocks_online_probe) value an observation or a probe by the
success probability of the best robust plan (qgolog_blocks_robust) in
the beliefs it may lead to.  Most of those beliefs differ from a known
one in one column only (an observation's outcome), so the success table
of the other columns (qgolog_blocks_robust:success_table/4) is made
once and combined with the one column that changes.  The values are
exactly robust_plan_distributions/4's `p_success`.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/blocks/robust)).
:- use_module(library(qgolog/qbelief/interval), [ quality_bounds/4 ]).
:- use_module(library(qgolog/blocks/online_belief), [ model_dist/3, belief_support/3 ]).

%!  beliefs_success(+Agent, -P) is det.
%
%   P is the success probability of the best robust plan under the
%   agent's beliefs (every column known).

beliefs_success(Agent, P) :-
    Agent = agent(Scale, Model, _, _, _, Goal, Beliefs, _, _),
    maplist(model_dist(Model), Beliefs, Dists),
    robust_success_probability(Scale, Dists, Goal, P).

%!  others_table(+Agent, +Column, -Table) is det.
%
%   Table is the success table (success_table/5) of every column of the
%   agent but Column, for Column's belief or any belief allowing fewer
%   counts (an observation's outcome): only the sums that Column's net
%   changes with positive probability can bring back to 0 are kept.

others_table(Agent, Column, Table) :-
    Agent = agent(Scale, Model, _, _, _, Goal, Beliefs, _, _),
    nth1(Column, Beliefs, B, Others),
    nth1(Column, Goal, G, OtherGoals),
    belief_support(Model, B, Low-High),
    quality_bounds(Scale, G, GL, GH),
    RLow is GL - High,
    RHigh is GH - Low,
    maplist(model_dist(Model), Others, Dists),
    success_table(Scale, Dists, OtherGoals, RLow-RHigh, Table).

%!  column_success(+Agent, +Column, +Dist, +Table, -P) is det.
%
%   P is the success probability of the best robust plan when Column's
%   count has distribution Dist and the other columns have the success
%   table Table (others_table/3).

column_success(Agent, Column, Dist, Table, P) :-
    Agent = agent(Scale, _, _, _, _, Goal, _, _, _),
    nth1(Column, Goal, G),
    success_table(Scale, [Dist], [G], ColumnTable),
    tables_success_probability(ColumnTable, Table, P).
