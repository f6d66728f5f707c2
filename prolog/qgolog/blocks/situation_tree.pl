:- module(qgolog_blocks_situation_tree,
          [ situation_tree/5,           % +Scale, +Observed, +Goal, +Options, -Tree
            scenario_situation_tree/4,  % +Request, +Options, -Scale, -Tree
            situation_children/4,       % +Scale, +Goal, +Beliefs, -Pairs
            plan_moves/2                % +Plan, -Moves
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The tree of situations near the root (the paper's Fig. 2)

From the beliefs of the observed columns, every possible `move(X,Y)` (the
paper's precondition: X \= Y and the main belief about X is not the zero
quality) leads to a child situation, in the paper's triangular belief model
(library(qgolog/qbelief/paper)).  The tree is cut at a small depth; the path of a
plan is marked, and with `expand(path)` only the situations on a chosen path
(by default the plan) are expanded beyond the first level, so the tree stays
readable.

A node is a dict

    situation{path:[[1,2],[1,3]],        % the moves from S0, columns from 1
              action:[1,3],              % the last move, or null at S0
              beliefs:[pb(P,Main), ...], % one belief per column
              believed:[medium, ...],    % main beliefs
              degrees:[[zero-0, small-1r4, ...], ...],
              goal_met:[true, false, ...],
              on_plan:true,              % the node lies on the plan's path
              children:[...],            % child nodes, in lexical move order
              elided:N}                  % possible moves not expanded here

The root also has the keys `goal` (the goal qualities) and `plan` (the
marked plan as `[F,T]` lists).

Degrees are exact rationals.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/scenario)).
:- use_module(library(qgolog/blocks/world)).
:- autoload(library(qgolog/blocks/solve), [solve/2]).

%!  situation_tree(+Scale, +Observed:list(atom), +Goal:list(atom),
%!                 +Options:list, -Tree:dict) is det.
%
%   Tree is the tree of situations from the beliefs of columns seen as
%   Observed, with goal qualities Goal.  Options:
%
%     - depth(+D): the depth of the tree (default 2, at most 4)
%     - plan(+Plan): the plan whose path is marked, a list of `move(F,T)`
%       or `[F,T]` (default [])
%     - expand(+How): `all` expands every node down to the depth; `path`
%       (default) expands the root and the nodes on the focus path only
%     - focus(+Path): the path expanded with `expand(path)`, a list of
%       `[F,T]` (default the plan's first D-1 moves)
%
%   @error domain_error(tree_depth, D) for a depth outside 0..4.

situation_tree(Scale, Observed, Goal, Options, Tree) :-
    must_be(list(atom), Observed),
    must_be(list(atom), Goal),
    option(depth(Depth), Options, 2),
    must_be(nonneg, Depth),
    (   Depth =< 4
    ->  true
    ;   domain_error(tree_depth, Depth)
    ),
    option(plan(Plan0), Options, []),
    plan_moves(Plan0, Plan),
    option(expand(Expand), Options, path),
    must_be(oneof([all, path]), Expand),
    (   option(focus(Focus0), Options)
    ->  plan_moves(Focus0, Focus)
    ;   Focus = Plan
    ),
    length(Observed, N),
    length(Goal, NG),
    (   N =:= NG
    ->  true
    ;   domain_error(goal_length(N), Goal)
    ),
    maplist(observed_belief(Scale), Observed, Beliefs),
    Ctx = ctx(Scale, Goal, Depth, Expand, Plan, Focus),
    tree_node(Ctx, [], null, Beliefs, 0, Tree0),
    Tree = Tree0.put(_{goal:Goal, plan:Plan}).

tree_node(Ctx, RevPath, Action, Beliefs, Level, Node) :-
    Ctx = ctx(Scale, Goal, Depth, Expand, Plan, Focus),
    reverse(RevPath, Path),
    maplist(belief_main, Beliefs, Believed),
    maplist(belief_degrees(Scale), Beliefs, Degrees),
    maplist(goal_met(Scale), Beliefs, Goal, GoalMet),
    (   prefix(Path, Plan)
    ->  OnPlan = true
    ;   OnPlan = false
    ),
    situation_children(Scale, Goal, Beliefs, Moves),
    length(Moves, NMoves),
    (   Level < Depth,
        expanded(Expand, Level, Path, Focus)
    ->  Level1 is Level + 1,
        maplist(child_node(Ctx, RevPath, Level1), Moves, Children),
        Elided = 0
    ;   Children = [],
        Elided = NMoves
    ),
    Node = situation{path:Path, action:Action, beliefs:Beliefs,
                     believed:Believed, degrees:Degrees, goal_met:GoalMet,
                     on_plan:OnPlan, children:Children, elided:Elided}.

expanded(all, _, _, _).
expanded(path, 0, _, _) :-
    !.
expanded(path, _, Path, Focus) :-
    prefix(Path, Focus).

child_node(Ctx, RevPath, Level, [F,T]-Beliefs, Node) :-
    tree_node(Ctx, [[F,T]|RevPath], [F,T], Beliefs, Level, Node).

goal_met(Scale, Belief, Goal, Met) :-
    (   goal_holds(Scale, Belief, Goal)
    ->  Met = true
    ;   Met = false
    ).

%!  scenario_situation_tree(+Request:dict, +Options:list, -Scale, -Tree) is det.
%
%   The situation tree of a scenario request (as for qgolog_blocks_solve:solve/2,
%   checked with check_request/2): from the qualities observed in its
%   initial counts, towards its goal, with the path of the plan that
%   solve/2 finds marked.  Options as for situation_tree/5; plan(Plan)
%   overrides the plan (then nothing is solved).

scenario_situation_tree(Request0, Options, Scale, Tree) :-
    check_request(Request0, Request),
    Scale = Request.scale,
    observe_counts(Scale, Request.initial, Observed),
    (   option(plan(_), Options)
    ->  Options1 = Options
    ;   solve(Request.put(trace, false), Result),
        Options1 = [plan(Result.plan)|Options]
    ),
    situation_tree(Scale, Observed, Request.goal, Options1, Tree).

%!  situation_children(+Scale, +Goal, +Beliefs:list, -Pairs:list) is det.
%
%   Pairs is `[From,To]-Beliefs1` for every possible move in the
%   situation with Beliefs, in lexical order of moves; Beliefs1 are the
%   beliefs after it.  Goal is unused but for symmetry with the tree.

situation_children(Scale, _Goal, Beliefs, Pairs) :-
    length(Beliefs, N),
    findall([F,T]-Beliefs1,
            ( between(1, N, F),
              nth1(F, Beliefs, BF),
              take_possible(Scale, BF),
              between(1, N, T),
              T =\= F,
              beliefs_after_move(Scale, F, T, Beliefs, Beliefs1)
            ),
            Pairs).

beliefs_after_move(Scale, F, T, Beliefs0, Beliefs) :-
    foldl(column_after_move(Scale, F, T), Beliefs0, Beliefs, 1, _).

column_after_move(Scale, F, T, B0, B, I, I1) :-
    I1 is I + 1,
    (   I =:= F
    ->  belief_after_take(Scale, B0, B)
    ;   I =:= T
    ->  belief_after_put(Scale, B0, B)
    ;   B = B0
    ).

%!  plan_moves(+Plan:list, -Moves:list) is det.
%
%   Moves is Plan as a list of `[From,To]`; Plan may hold `move(F,T)`
%   terms, `[F,T]` lists or `F-T` pairs.
%
%   @error type_error(move, X) for anything else.

plan_moves(Plan, Moves) :-
    must_be(list, Plan),
    maplist(plan_move, Plan, Moves).

plan_move(X, M) :-
    (   X = move(F,T)
    ->  true
    ;   X = [F,T]
    ->  true
    ;   X = F-T
    ->  true
    ;   type_error(move, X)
    ),
    must_be(positive_integer, F),
    must_be(positive_integer, T),
    M = [F,T].

/* Example:

?- paper_scale(S), situation_tree(S, [medium,small], [small,medium],
                                  [depth(1)], T),
   length(T.children, N).
N = 2.
*/
