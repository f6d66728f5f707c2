:- module(qgolog_blocks_brute,
          [ brute_plan/5                % +Scale, +Observed, +Goal, -Plan, -Reached
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Brute-force reference planner for the paper's belief model

Breadth-first search over joint belief vectors (one pb(P, Main) per
column, qgolog_qbelief_paper), with a visited set.  Moves are tried in lexical
order `move(1,2)`, `move(1,3)`, ..., `move(2,1)`, ..., so the first goal
situation found is reached by the shortest plan that comes first in
lexical order.  When no situation satisfies the goal, the whole reachable
space is explored and the closest situation is returned: most columns
whose goal test holds, then the smallest sum of quality-index distances
between main belief and goal, then the fewest moves (first found).

This is the oracle of the tests of qgolog_blocks_optimal; it is exponential in
the number of columns and meant for 2-5 columns on small scales.

    ?- paper_scale(S), brute_plan(S, [medium,small,zero,large,medium],
                                   [small,small,medium,medium,small], P, R),
       length(P, N).
    N = 9, R = true.
*/

:- use_module(library(assoc)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).

%!  brute_plan(+Scale, +Observed:list(atom), +Goal:list(atom),
%!             -Plan:list, -Reached:boolean) is det.
%
%   Plan is the lexically first shortest plan reaching Goal (Reached =
%   true), or the plan to the closest reachable situation (Reached =
%   false).

brute_plan(Scale, Observed, Goal, Plan, Reached) :-
    must_be(list(atom), Observed),
    must_be(list(atom), Goal),
    maplist(observed_belief(Scale), Observed, Bs0),
    belief_table(Scale, Goal, Bs0, Table),
    length(Observed, N),
    numlist(1, N, Cols),
    findall(X-Y, ( member(X, Cols), member(Y, Cols), X =\= Y ), Moves),
    table_closeness(Table, Goal, Bs0, 0, Key0),
    list_to_assoc([Bs0-true], Visited0),
    (   Key0 = k(0, _, _)
    ->  Plan = [], Reached = true
    ;   bfs([Bs0-[]], [], Table, Goal, Moves, 0, Visited0,
            best(Key0, []), Plan, Reached)
    ).

%   bfs(+Frontier, +Next, ...): level by level, order preserved.
bfs([], [], _, _, _, _, _, best(_, Rev), Plan, false) :-
    !,
    reverse(Rev, Plan).
bfs([], Next0, Table, Goal, Moves, D0, Vis, Best, Plan, Reached) :-
    !,
    reverse(Next0, Next),
    D is D0 + 1,
    bfs(Next, [], Table, Goal, Moves, D, Vis, Best, Plan, Reached).
bfs([Bs-Rev|Front], Next0, Table, Goal, Moves, D, Vis0, Best0,
    Plan, Reached) :-
    D1 is D + 1,
    expand(Moves, Bs, Rev, Table, Goal, D1, Vis0, Vis, Next0, Next,
           Best0, Best, Found),
    (   Found = found(FRev)
    ->  reverse(FRev, Plan), Reached = true
    ;   bfs(Front, Next, Table, Goal, Moves, D, Vis, Best, Plan, Reached)
    ).

expand([], _, _, _, _, _, Vis, Vis, Next, Next, Best, Best, none).
expand([X-Y|Ms], Bs, Rev, Table, Goal, D, Vis0, Vis, Next0, Next,
       Best0, Best, Found) :-
    (   table_move(Table, move(X, Y), Bs, Bs1),
        \+ get_assoc(Bs1, Vis0, _)
    ->  put_assoc(Bs1, Vis0, true, Vis1),
        Rev1 = [move(X,Y)|Rev],
        table_closeness(Table, Goal, Bs1, D, Key),
        (   Key = k(0, _, _)
        ->  Found = found(Rev1), Vis = Vis1, Next = Next0, Best = Best0
        ;   Best0 = best(Key0, _),
            (   Key @< Key0
            ->  Best1 = best(Key, Rev1)
            ;   Best1 = Best0
            ),
            expand(Ms, Bs, Rev, Table, Goal, D, Vis1, Vis,
                   [Bs1-Rev1|Next0], Next, Best1, Best, Found)
        )
    ;   expand(Ms, Bs, Rev, Table, Goal, D, Vis0, Vis, Next0, Next,
               Best0, Best, Found)
    ).
