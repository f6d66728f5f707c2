:- module(closeness_oracle,
          [ beliefs_closeness/4         % +Scale, +Goal, +Beliefs, -FailingDistance
          ]).

/** <module> The closeness of column beliefs to a goal, for the planner tests

Computed straight from the paper model (qgolog_qbelief_paper), not from
the planners' tables, so the tests of the optimal planner can check the
closeness its plans reach against it.
*/

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).

%!  beliefs_closeness(+Scale, +Goal:list, +Beliefs:list, -FD) is det.
%
%   FD is Failing-Distance: how many columns' beliefs (pb/2) fail the
%   goal test of their goal quality, and the sum over the columns of the
%   quality-index distance between main belief and goal (DESIGN.md).

beliefs_closeness(Scale, Goal, Beliefs, Failing-Dist) :-
    scale_quality_names(Scale, Names),
    foldl(column_closeness(Scale, Names), Goal, Beliefs, 0-0, Failing-Dist).

column_closeness(Scale, Names, G, B, F0-D0, F-D) :-
    (   goal_holds(Scale, B, G)
    ->  F = F0
    ;   F is F0 + 1
    ),
    B = pb(_, Main),
    nth0(IM, Names, Main), !,
    nth0(IG, Names, G), !,
    D is D0 + abs(IM - IG).
