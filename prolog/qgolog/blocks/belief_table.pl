:- module(qgolog_blocks_belief_table,
          [ belief_table/4,             % +Scale, +Goals, +Beliefs, -Table
            belief_closure/4,           % +Beliefs, +Scale, +Seen0, -Seen
            table_move/4,               % +Table, +Move, +Beliefs0, -Beliefs
            table_closeness/5,          % +Table, +Goals, +Beliefs, +Moves, -Key
            list_two_replaced/6         % +List0, +X, +EX, +Y, +EY, -List
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The beliefs a column can reach, tabulated

The planners that search joint belief vectors (qgolog_blocks_brute,
qgolog_blocks_optimal) look up, for every column belief they meet, its successor
after a take and after a put, and its closeness to each goal quality.
belief_table/4 computes these once with the paper's model (qgolog_qbelief_paper)
for all beliefs reachable from the start:

    table(Trans, Close)

Trans maps a belief to `t(AfterTake, AfterPut)` (AfterTake is `none` when
the precondition forbids a take); Close maps `Goal-Belief` to
`c(Failing, Distance)`: Failing is 0 when the goal test holds, else 1, and
Distance the quality-index distance between main belief and goal.
*/

:- use_module(library(assoc)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).

%!  belief_table(+Scale, +Goals:list, +Beliefs:list, -Table) is det.
%
%   The table of every belief reachable from Beliefs, for the goal
%   qualities in Goals.

belief_table(Scale, Goals, Bs0, table(Trans, Close)) :-
    sort(Bs0, Start),
    belief_closure(Start, Scale, [], All),
    maplist(belief_transition(Scale), All, TransPairs),
    list_to_assoc(TransPairs, Trans),
    scale_quality_names(Scale, Names),
    sort(Goals, GoalSet),
    findall((G-B)-c(F, D),
            ( member(G, GoalSet),
              member(B, All),
              belief_closeness(Scale, Names, G, B, F, D)
            ),
            ClosePairs),
    list_to_assoc(ClosePairs, Close).

%!  belief_closure(+Beliefs:list, +Scale, +Seen0:list, -Seen:list) is det.
%
%   Seen is Seen0 with every belief reachable from Beliefs by takes and
%   puts on one column.

belief_closure([], _, Seen, Seen).
belief_closure([B|Bs], Scale, Seen0, Seen) :-
    (   memberchk(B, Seen0)
    ->  belief_closure(Bs, Scale, Seen0, Seen)
    ;   belief_transition(Scale, B, B-t(BT, BP)),
        (   BT == none
        ->  Next = [BP|Bs]
        ;   Next = [BT, BP|Bs]
        ),
        belief_closure(Next, Scale, [B|Seen0], Seen)
    ).

belief_transition(Scale, B, B-t(Take, Put)) :-
    (   take_possible(Scale, B)
    ->  belief_after_take(Scale, B, Take)
    ;   Take = none
    ),
    belief_after_put(Scale, B, Put).

belief_closeness(Scale, Names, G, B, F, D) :-
    (   goal_holds(Scale, B, G)
    ->  F = 0
    ;   F = 1
    ),
    B = pb(_, Main),
    once(nth0(IM, Names, Main)),
    once(nth0(IG, Names, G)),
    D is abs(IM - IG).

%!  table_move(+Table, +Move, +Beliefs0:list, -Beliefs:list) is semidet.
%
%   Beliefs are the column beliefs (numbered from 1) after
%   `move(X, Y)`; fails when X = Y or the precondition forbids the take.

table_move(table(Trans, _), move(X, Y), Bs0, Bs) :-
    X =\= Y,
    nth1(X, Bs0, BX),
    get_assoc(BX, Trans, t(BX1, _)),
    BX1 \== none,
    nth1(Y, Bs0, BY),
    get_assoc(BY, Trans, t(_, BY1)),
    list_two_replaced(Bs0, X, BX1, Y, BY1, Bs).

%!  list_two_replaced(+List0:list, +X:integer, +EX, +Y:integer, +EY,
%!                    -List:list) is det.
%
%   List is List0 with its X-th element (from 1) replaced by EX and its
%   Y-th by EY (X and Y different): the columns of a move.

list_two_replaced(List0, X, EX, Y, EY, List) :-
    set_two(List0, 1, X, EX, Y, EY, List).

set_two([], _, _, _, _, _, []).
set_two([B|Bs], I, X, BX, Y, BY, [B1|Bs1]) :-
    (   I =:= X
    ->  B1 = BX
    ;   I =:= Y
    ->  B1 = BY
    ;   B1 = B
    ),
    I1 is I + 1,
    set_two(Bs, I1, X, BX, Y, BY, Bs1).

%!  table_closeness(+Table, +Goals:list, +Beliefs:list, +Moves:integer,
%!                  -Key) is det.
%
%   Key = k(Failing, Distance, Moves): how many columns fail their goal
%   test, the sum of their distances between main belief and goal, and
%   Moves; smaller (standard order) is closer, Failing = 0 is the goal.

table_closeness(table(_, Close), Goals, Bs, Moves, k(Failing, Dist, Moves)) :-
    foldl(column_closeness(Close), Goals, Bs, 0-0, Failing-Dist).

column_closeness(Close, G, B, F0-D0, F-D) :-
    get_assoc(G-B, Close, c(F1, D1)),
    F is F0 + F1,
    D is D0 + D1.
