:- module(qgolog_blocks_search_planner,
          [ search_plan/7,              % +Scale, +Observed, +Goal, +Options, -Plan, -Reached, -Stats
            blocks_domain/5,            % +Scale, +Observed, +Goal, -Domain, -Columns
            goal_condition/3,           % +Columns, +Goal, -Condition
            remaining_moves/5           % +Scale, +Columns, +Goal, +State, -Lower
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The paper-faithful planner: the engine's search over the domain

The moving-blocks action theory is generated for the scale
(qgolog_qbelief_laws:paper_laws/3), the initial situation is the observed
qualities, and the engine searches the program

    [star(pi(X, pi(Y, move(X, Y)))), ?(GoalReached)]

breadth-first, trying move(1,2), move(1,3), ..., move(2,1), ... in that
order.  The first execution found is the shortest plan that comes first in
lexical order, which is the plan that reproduces the paper's Tables 3-5.
The search is guided by an admissible lower bound on the moves still
needed (remaining_moves/5), which the engine uses for iterative deepening
without changing the answer.

When the believed goal cannot be reached, the engine explores every
reachable situation and the planner returns the closest one (DESIGN.md):
most columns whose goal test holds, then the smallest sum of distances
between main belief and goal, then the fewest moves.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/search)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/qbelief/laws)).
:- use_module(library(qgolog/blocks/optimal), [closeness_lower_bound/4]).

:- multifile prolog:message//1.

%!  search_plan(+Scale, +Observed, +Goal, +Options, -Plan, -Reached, -Stats) is det.
%
%   Plan with the engine's search.  Options are passed to the engine
%   (max_depth(N), max_nodes(N), default 20,000 nodes, for the goal
%   search; closest_nodes(N), default 5,000, for the closest situation);
%   heuristic(false) switches the lower bound off (plain breadth-first,
%   same answer, slower).  When the goal search ends without a plan
%   (no plan, or its node bound), the closest situation is searched
%   breadth-first; if the node bound cuts that short, Stats has a
%   `bound` key and the plan leads to the closest situation seen.
%
%   @error qgolog(search_bound(Stats)) if a bound stops the search
%   before any situation was scored.

search_plan(Scale, Observed, Goal, Options0, Plan, Reached, Stats) :-
    blocks_clauses(Scale, Observed, Goal, Clauses, Columns),
    with_domain_from_clauses(
        moving_blocks, Clauses, Domain,
        search_in(Domain, Scale, Observed, Goal, Columns, Options0,
                  Plan, Reached, Stats)).

search_in(Domain, Scale, Observed, Goal, Columns, Options0,
          Plan, Reached, Stats) :-
    goal_condition(Columns, Goal, Condition),
    Program = [star(pi(X, pi(Y, move(X, Y)))), ?(Condition)],
    option(max_nodes(MaxNodes), Options0, 20000),
    merge_options([max_nodes(MaxNodes)], Options0, Options),
    (   select_option(heuristic(false), Options, Options1)
    ->  SearchOptions = Options1
    ;   SearchOptions = [heuristic(qgolog_blocks_search_planner:remaining_moves(Scale, Columns, Goal))
                        |Options]
    ),
    (   lacks_blocks(Scale, Observed, Goal)
    ->  Result = no_execution(_{nodes:0, depth:0})
    ;   search_program(Domain, Program, SearchOptions, Result)
    ),
    (   Result = found(Plan, _, Stats)
    ->  Reached = true
    ;   exclude(is_heuristic_option, Options, BestOptions0),
        option(closest_nodes(CN), Options0, 5000),
        merge_options([max_nodes(CN)], BestOptions0, BestOptions),
        closeness_lower_bound(Scale, Observed, Goal, Bound),
        closest_plan(Domain, Scale, Columns, Goal, Bound, BestOptions, Plan,
                     Reached, Stats)
    ).

%   No plan can reach the goal when the columns together would have to
%   rise: a move lowers one position and raises another by at most one
%   (a put at the top raises nothing), so the sum of positions never
%   grows.
lacks_blocks(Scale, Observed, Goal) :-
    foldl(rise_needed(Scale), Observed, Goal, 0, Rise),
    Rise > 0.

rise_needed(Scale, Seen, Goal, R0, R) :-
    observed_belief(Scale, Seen, pb(P, _)),
    goal_positions(Scale, Goal, Low, _),
    R is R0 + Low - P.

is_heuristic_option(heuristic(_)).

%   Breadth-first over every reachable situation for the closest one,
%   stopping early at the first situation as close as Bound, a proven
%   lower bound (qgolog_blocks_optimal:closeness_lower_bound/4; 0-0 is the goal
%   itself, which turns up here when the goal search above stopped at
%   its node bound).  Stats has `bound` when the node bound cut the
%   exploration short: then the answer is the closest situation among
%   those explored.
closest_plan(Domain, Scale, Columns, Goal, Bound, Options, Plan, Reached,
             Stats) :-
    Program = star(pi(X, pi(Y, move(X, Y)))),
    search_best(Domain, Program, closeness(Scale, Columns, Goal),
                [stop_at(Bound)|Options], Result),
    (   Result = found(Plan, State, Stats)
    ->  closeness(Scale, Columns, Goal, State, Missed-_),
        (   Missed =:= 0
        ->  Reached = true
        ;   Reached = false
        )
    ;   Result = bound_reached(Stats)
    ->  throw(error(qgolog(search_bound(Stats)), _))
    ).

%!  blocks_domain(+Scale, +Observed, +Goal, -Domain, -Columns) is det.
%
%   The engine domain of the moving-blocks problem with the columns
%   1..N seen as Observed and the goal Goal.

blocks_domain(Scale, Observed, Goal, Domain, Columns) :-
    blocks_clauses(Scale, Observed, Goal, Clauses, Columns),
    domain_from_clauses(moving_blocks, Clauses, Domain).

blocks_clauses(Scale, Observed, Goal, Clauses, Columns) :-
    length(Observed, N),
    numlist(1, N, Columns),
    paper_laws(Scale, Columns, Laws),
    paper_initially(Scale, Columns, Observed, Goal, Initially),
    append(Laws, Initially, Clauses).

%!  goal_condition(+Columns, +Goal, -Condition) is det.
%
%   The strict goal test as a condition of the engine: for every column
%   the degree of its goal quality is greater than 1/2.

goal_condition(Columns, Goal, Condition) :-
    maplist([C, Q, Fluent > 1r2]>>(Fluent =.. [Q, C]), Columns, Goal, Tests),
    conjunction(Tests, Condition).

conjunction([], true).
conjunction([T], T) :-
    !.
conjunction([T|Ts], and(T, C)) :-
    conjunction(Ts, C).

%   The belief of column C in an engine state, as a qgolog_qbelief_paper term.
state_belief(Scale, State, C, pb(P, Main)) :-
    scale_granularity(Scale, G),
    scale_quality_names(Scale, Names),
    foldl(weighted_position(State, C, G), Names, 0-0, P0-_),
    P is integer(P0),
    state_value(State, believe(C), Main).

weighted_position(State, C, G, Q, P0-K, P-K1) :-
    F =.. [Q, C],
    state_value(State, F, D),
    P is P0 + G*K*D,
    K1 is K + 1.

%!  remaining_moves(+Scale, +Columns, +Goal, +State, -Lower) is det.
%
%   An admissible lower bound on the moves still needed: each move takes
%   one block from one column and puts one on another, so at least as
%   many moves as the blocks that columns above their goal must lose,
%   and as the blocks that columns below it must gain.

remaining_moves(Scale, Columns, Goal, State, Lower) :-
    foldl(column_need(Scale, State), Columns, Goal, 0-0, Takes-Puts),
    Lower is max(Takes, Puts).

column_need(Scale, State, C, Q, T0-P0, T-P) :-
    state_belief(Scale, State, C, pb(Pos, _)),
    goal_positions(Scale, Q, Low, High),
    T is T0 + max(0, Pos - High),
    P is P0 + max(0, Low - Pos).

%   Score of a situation for the closest-situation search: smaller is
%   closer.
closeness(Scale, Columns, Goal, State, Missed-Distance) :-
    foldl(column_closeness(Scale, State), Columns, Goal, 0-0,
          Missed-Distance).

column_closeness(Scale, State, C, Q, M0-D0, M-D) :-
    state_belief(Scale, State, C, B),
    (   goal_holds(Scale, B, Q)
    ->  M = M0
    ;   M is M0 + 1
    ),
    B = pb(_, Main),
    scale_quality_index(Scale, Main, I),
    scale_quality_index(Scale, Q, J),
    D is D0 + abs(I - J).

prolog:message(error(qgolog(search_bound(Stats)), _)) -->
    [ 'The search stopped at its bound after ~w nodes; try the optimal planner or raise --max-nodes.'-[Stats.nodes] ].
