:- module(qgolog_blocks_lexical,
          [ lexical_plan/5,             % +Scale, +Observed, +Goal, -Plan, -Reached
            lexical_plan/6,             % +Scale, +Observed, +Goal, -Plan, -Reached, -Stats
            lexical_context/2,          % +Scale, -Context
            lexical_plan_in/6,          % +Context, +Observed, +Goal, -Plan, -Reached, -Stats
            lexical_class_plans/3,      % +Context, +Arrangements, -Plans
            lexical_class_plans/4,      % +Context, +Memory, +Arrangements, -Plans
            lexical_memory_new/1,       % -Memory
            lexical_memory_free/1       % +Memory
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The paper's planner, exact: the lexical-first shortest plan

The paper's robot runs the plan that breadth-first search finds when it
tries `move(1,2)`, `move(1,3)`, ..., `move(2,1)`, ... in that order: the
shortest plan that comes first in lexical order of its moves (DESIGN.md;
it reproduces the paper's Tables 3-5).  When the goal cannot be reached,
the plan leads to the *closest* situation: most columns whose goal test
holds, then the smallest sum of quality-index distances between main
belief and goal, then the fewest moves, and among those plans the first
in lexical order.  This module returns exactly that plan, fast.

**Target.**  The target is first the goal itself (closeness 0-0), when
the bound below does not rule it out, tried with the bound's budget
only; then the lower bound Fail-Dist on the closeness of every
reachable situation (with a lower bound on the moves) of
qgolog_blocks_plan_bound's knapsack over the columns' ends, as
qgolog_blocks_lexical_knapsack tabulates it, counting the last move's
put (the start itself when it is no worse).  If some plan reaches the
target, nothing is closer, and the iterative deepening below finds the
shortest such plan.  Only when no plan reaches either within a few
moves more than the lower bounds (or within a node budget) does the
planner ask qgolog_blocks_optimal for the closest situation and its
length, and search again towards that.

**Iterative deepening, lexical order.**  A depth-first search in
lexical order of moves with a budget of R moves: at each situation,
take the first move after which the target is still reachable within
the budget left.  The first plan found with budget R is the lexically
first plan of at most R moves; the budget starts at a lower bound and
grows by one until a plan is found, so a failed budget proves that no
shorter plan exists and the plan is the lexical-first *shortest* one.
A situation is dropped when the admissible lower bound of
qgolog_blocks_lexical_bound (or, where it helps, the knapsack bound of
qgolog_blocks_lexical_knapsack) exceeds the budget left, or when it
already failed with at least that budget.

**Symmetry.**  Columns with the same goal and belief are
interchangeable for how far the target is, though not for the lexical
order, so the memory of the search (failed budgets, budgets known to
suffice, the moves known to stay on a shortest plan) is kept under the
multiset of the columns' (goal, belief), and at each situation a move
between columns of the same two kinds as a move already tried there is
not searched again.

**Shared work (lexical_class_plans/3).**  The suffix of a lexical-first
shortest plan is the lexical-first shortest plan of the situation it
starts from, and which moves keep a plan shortest depends only on the
multiset.  So the arrangements of one multiset of (observed, goal)
column types share one memory: after the first arrangement's plan, each
further plan is a walk that takes, at each situation, the lexically
first move between two kinds of columns known to lead one move closer
(computed once per multiset situation).  The experiments plan every
(observation, goal) pair this way.

    ?- paper_scale(S), lexical_plan(S, [medium,small,zero,large,medium],
                                     [small,small,medium,medium,small], P, R).
    P = [move(1,2), move(1,3), move(1,3), move(4,3), move(4,3), move(4,3),
         move(5,3), move(5,3), move(5,3)],
    R = true.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/lexical_context)).
:- use_module(library(qgolog/blocks/lexical_bound)).
:- use_module(library(qgolog/blocks/optimal)).
:- use_module(library(qgolog/blocks/optimal_relay), [relay_plan/5]).

:- multifile prolog:message//1.

%!  lexical_plan(+Scale, +Observed:list(atom), +Goal:list(atom),
%!               -Plan:list, -Reached:boolean) is det.
%
%   Plan is the shortest list of move(From, To) that comes first in
%   lexical order of moves and after which every column's goal test
%   holds (Reached = true); if there is none, the lexical-first shortest
%   plan to the closest reachable situation (Reached = false).
%
%   @error qgolog(column_count_mismatch(NObserved, NGoal)) if the lists
%          differ in length.
%   @error qgolog(unknown_quality(Q, Names)) for a quality not on Scale.
%   @error qgolog(not_paper_scale(Name, Why)) for a scale unfit for the
%          paper model.
%   @error qgolog(lexical_too_many_columns(N, Max)) for more than 12
%          columns.
%   @error qgolog(lexical_scale_too_large(Top, Max)) for a scale whose
%          top count is above 100.
%   @error qgolog(lexical_beyond_bound(N, Fail-Dist, Slack)) when no plan
%          reaches the closeness bound within Slack moves more than its
%          length bound and the optimal planner refuses the N columns
%          (more than 8, no method of its own proving a plan).

lexical_plan(Scale, Observed, Goal, Plan, Reached) :-
    lexical_plan(Scale, Observed, Goal, Plan, Reached, _).

%!  lexical_plan(+Scale, +Observed, +Goal, -Plan, -Reached, -Stats) is det.
%
%   As lexical_plan/5; Stats is a dict `_{nodes:N, budgets:B,
%   closeness:F-D, target:T}`: N situations expanded by the search, B
%   the budgets tried, F-D the failing columns and the sum of distances
%   at the end of the plan, T `bound` when the closeness bound was the
%   target, `optimal` when the optimal planner gave it.

lexical_plan(Scale, Observed, Goal, Plan, Reached, Stats) :-
    check_input(Scale, Observed, Goal),
    lexical_context(Scale, SC),
    lexical_plan_in(SC, Observed, Goal, Plan, Reached, Stats).

check_input(Scale, Observed, Goal) :-
    scenario_columns_check(Scale, Observed, Goal),
    length(Observed, N),
    max_columns(Max),
    (   N =< Max
    ->  true
    ;   throw(error(qgolog(lexical_too_many_columns(N, Max)), _))
    ).

%   The most columns the lexical search plans: it tries the moves
%   between every two columns at each step, and its bound splits the
%   closeness over the columns.
max_columns(12).

%   The largest top count of a scale the lexical search plans on: its
%   context tabulates figures for every pair of belief positions, which
%   grows about as the cube of the positions.
max_top_count(100).

lexical_scale_check(Scale) :-
    scale_top_count(Scale, Top),
    max_top_count(Max),
    (   Top =< Max
    ->  true
    ;   throw(error(qgolog(lexical_scale_too_large(Top, Max)), _))
    ).

%!  lexical_context(+Scale, -Context) is det.
%
%   The figures of every belief and goal quality of Scale that the
%   lexical search needs (qgolog_blocks_lexical_context:scale_context/3),
%   computed once for many plans: the last scale's context is kept in a
%   global variable of the calling thread (a cache of this pure
%   function of Scale, so each thread builds its own).  Not tabled: a
%   tabled context answered in the web server's worker threads crashed
%   SWI-Prolog 9.0.4's garbage collector.  About 10-20 ms on the
%   paper's scale.

lexical_context(Scale, SC) :-
    (   nb_current(qgolog_lexical_context, Scale0-SC0),
        Scale0 =@= Scale
    ->  SC = SC0
    ;   lexical_scale_check(Scale),
        scale_quality_names(Scale, Names),
        maplist(observed_belief(Scale), Names, Bs0),
        scale_context(Scale, Bs0, SC),
        nb_setval(qgolog_lexical_context, Scale-SC)
    ).

%!  lexical_plan_in(+Context, +Observed, +Goal, -Plan, -Reached, -Stats)
%!  is det.
%
%   As lexical_plan/6, in a Context of lexical_context/2 (input checked
%   by the caller).

lexical_plan_in(SC, Observed, Goal, Plan, Reached, Stats) :-
    setup_call_cleanup(
        memo_new(M),
        class_first(SC, Observed, Goal, M, Plan, Reached, _, _, Stats),
        memo_free(M)).

%!  lexical_class_plans(+Context, +Arrangements:list, -Plans:list) is det.
%
%   Arrangements is a list of Observed-Goal pairs whose columns are
%   permutations of one another (the same multiset of observed-goal
%   column types); Plans has, for each, Plan-Reached as lexical_plan/5
%   gives it.  The plans share one memory (see the module comment).

lexical_class_plans(SC, Arrs, Plans) :-
    setup_call_cleanup(
        lexical_memory_new(M),
        lexical_class_plans(SC, M, Arrs, Plans),
        lexical_memory_free(M)).

%!  lexical_class_plans(+Context, +Memory, +Arrangements, -Plans) is det.
%
%   As lexical_class_plans/3 in a Memory of lexical_memory_new/1, which
%   may be shared by many calls with the same number of columns: its
%   entries are kept under the target's closeness and the multiset of
%   the columns' goals and beliefs, so they hold for every pair.

lexical_class_plans(_, _, [], []) :-
    !.
lexical_class_plans(SC, M, [O-G|Arrs], [Plan-Reached|Plans]) :-
    class_first(SC, O, G, M, Plan, Reached, Target, Knapsack, _),
    length(Plan, R0),
    maplist(class_walk(SC, M, Target, Knapsack, R0, Reached), Arrs, Plans).

%!  lexical_memory_new(-Memory) is det.
%!  lexical_memory_free(+Memory) is det.
%
%   A search memory for lexical_class_plans/4 (tries; free it when done).

lexical_memory_new(M) :-
    memo_new(M).

lexical_memory_free(M) :-
    memo_free(M).

%   The walks of the other arrangements use the knapsack bound when the
%   first plan's search did (Knapsack `on`), and no bound at their start.
class_walk(SC, M, Target, Knapsack, R0, Reached, O-G, Plan-Reached) :-
    context_ids(SC, O, Ids),
    pair_context(SC, G, Target, Ctx0),
    (   Knapsack == on
    ->  Ctx = Ctx0
    ;   without_knapsack(Ctx0, Ctx)
    ),
    walk(Ctx, M, Ids, R0, Plan).

%   class_first(+SC, +O, +G, +M, -Plan, -Reached, -Target, -Knapsack,
%               -Stats): the plan of one pair, with the target closeness
%   it reaches and whether its search used the knapsack bound (`on` or
%   `none`).
class_first(SC, Observed, Goal, M, Plan, Reached, F-D, Knapsack, Stats) :-
    context_ids(SC, Observed, Ids0),
    search_context(SC, Goal, 0-0, M, Ids0, CtxGoal, HGoal),
    slack(Slack),
    node_budget(Budget),
    memo_nodes(M, Nodes0),
    Nodes is Nodes0 + Budget,
    (   HGoal \== inf,
        quick_nodes(HGoal, Quick),
        QuickNodes is Nodes0 + Quick,
        budgets(HGoal, HGoal, CtxGoal, M, Ids0, QuickNodes, Plan0, 1, Budgets)
    ->  Target = 0-0,
        Used = CtxGoal,
        How = bound
    ;   closeness_bound(SC, Observed, Goal, M, Ids0, k(F0, D0, L0)),
        search_context(SC, Goal, F0-D0, M, Ids0, Ctx0, H0),
        H0 \== inf,
        R0 is max(L0, H0),
        Max is R0 + Slack,
        budgets(R0, Max, Ctx0, M, Ids0, Nodes, Plan0, 1, Budgets)
    ->  Target = F0-D0,
        Used = Ctx0,
        How = bound
    ;   catch(optimal_target_plan(SC, Observed, Goal, Ids0, M, Plan0,
                                  Target, Used, Budgets),
              error(qgolog(optimal_limit(_, _, _)), _),
              fail)
    ->  How = optimal
    ;   unlimited_bound_plan(SC, Observed, Goal, M, Ids0, Plan0, Target,
                             Used, Budgets),
        How = bound
    ),
    (   arg(10, Used, none)
    ->  Knapsack = none
    ;   Knapsack = on
    ),
    Plan = Plan0,
    Target = F-D,
    (   F =:= 0
    ->  Reached = true
    ;   Reached = false
    ),
    memo_nodes(M, Nodes1),
    N is Nodes1 - Nodes0,
    Stats = _{nodes:N, budgets:Budgets, closeness:F-D, target:How}.

%   optimal_target_plan(+SC, +Observed, +Goal, +Ids0, +M, -Plan, -Target,
%                       -Ctx, -Budgets): the lexical-first shortest plan
%   to the closeness of the optimal planner's plan (the closest
%   situation), within its length, searched in Ctx.
optimal_target_plan(SC, Observed, Goal, Ids0, M, Plan, Target, Ctx, Budgets) :-
    SC = sc(Scale, _, _, _, _, _, _),
    optimal_plan(Scale, Observed, Goal, Best, _, Method),
    pair_context(SC, Goal, Target, Ctx0),
    replay_ids(Ctx0, Best, Ids0, IdsEnd),
    ids_closeness(Ctx0, IdsEnd, Target),
    search_context(SC, Goal, Target, M, Ids0, Ctx, _),
    length(Best, Length),
    first_budget(Method, Ctx, Ids0, Length, R1),
    budgets(R1, Length, Ctx, M, Ids0, inf, Plan, 1, Budgets).

%   unlimited_bound_plan(+SC, +Observed, +Goal, +M, +Ids0, -Plan,
%                        -Target, -Ctx, -Budgets): where the optimal
%   planner refuses the scenario (more than 8 columns and no method of
%   its own proves a plan: e.g. blocks destroyed at the top of two
%   columns in turn), the search goes on towards the closeness bound
%   with no limit on the situations it expands, up to unlimited_slack/1
%   budgets above the bounds.  Still exact; it may take long (the CLI's
%   --time-limit stops it with one sentence).
unlimited_bound_plan(SC, Observed, Goal, M, Ids0, Plan, F0-D0, Ctx0,
                     Budgets) :-
    closeness_bound(SC, Observed, Goal, M, Ids0, k(F0, D0, L0)),
    search_context(SC, Goal, F0-D0, M, Ids0, Ctx0, H0),
    unlimited_slack(Slack),
    length(Goal, N),
    (   H0 \== inf,
        R0 is max(L0, H0),
        Max is R0 + Slack,
        budgets(R0, Max, Ctx0, M, Ids0, 1.0e18, Plan0, 1, Budgets0) % no node limit, fails past Max
    ->  Plan = Plan0,
        Budgets = Budgets0
    ;   throw(error(qgolog(lexical_beyond_bound(N, F0-D0, Slack)), _))
    ).

%   How many budgets above the lower bounds the search tries towards the
%   closeness bound, and how many situations it expands, before it asks
%   the optimal planner (the bound's closeness may be out of reach); and
%   how many budgets it tries with no limit on the situations when the
%   optimal planner cannot answer.
slack(3).
node_budget(20000).
unlimited_slack(6).

%   The goal is tried first with one budget, the bound's, and few
%   situations: most reachable goals are planned so without the
%   closeness bound's knapsack; the others go on from there.
quick_nodes(H, N) :-
    N is 50 + 4 * H.

%   The first budget towards the optimal planner's closeness: it proves
%   its length minimal for every method but `absorbing`; for `absorbing`
%   the budgets grow from the search's own lower bound.
first_budget(Method, Ctx, Ids0, Length, R0) :-
    (   Method \== absorbing
    ->  R0 = Length
    ;   state_lower(Ctx, Ids0, H0),
        R0 is min(Length, H0)
    ).

%   Budgets R0, R0+1, ..., Max: the first that admits a plan; fails when
%   none does or the memory's count of expanded situations passed Nodes.
budgets(R, Max, Ctx, M, Ids0, Nodes, Plan, B, Budgets) :-
    (   limited_descent(Ctx, M, Ids0, R, Nodes, Plan0)
    ->  Plan = Plan0,
        Budgets = B
    ;   R < Max,
        memo_nodes(M, N),
        N =< Nodes
    ->  R1 is R + 1,
        B1 is B + 1,
        budgets(R1, Max, Ctx, M, Ids0, Nodes, Plan, B1, Budgets)
    ;   Nodes == inf
    ->  throw(error(qgolog(lexical_no_plan(Max)), _))
    ).

%   A descent stopped (failing) when the memory's count of expanded
%   situations passes Nodes; what it learnt stays true.
limited_descent(Ctx, M, Ids0, R, Nodes, Plan) :-
    setup_call_cleanup(
        nb_setarg(5, M, Nodes),
        catch(descent(Ctx, M, Ids0, R, Plan), qgolog_lexical_node_limit, fail),
        nb_setarg(5, M, inf)).

%   ---------------------------------------------------------------
%   The memory: failed budgets, sufficient budgets, good moves
%   ---------------------------------------------------------------

%   memo(Dead, Ok, Good, Nodes, Limit): tries from a state's key to the largest
%   budget known to fail and the least budget known to suffice, and from
%   a state's key and a kind of move (column codes) to 1 when that move
%   leads one move closer, else 0; Nodes counts the situations expanded,
%   and a descent stops when it passes Limit (limited_descent/6).
memo_new(memo(Dead, Ok, Good, 0, inf, Strong, Folds, Tables, off)) :-
    trie_new(Dead),
    trie_new(Ok),
    trie_new(Good),
    trie_new(Strong),
    trie_new(Folds),
    trie_new(Tables).

memo_free(memo(Dead, Ok, Good, _, _, Strong, Folds, Tables, _)) :-
    trie_destroy(Dead),
    trie_destroy(Ok),
    trie_destroy(Good),
    trie_destroy(Strong),
    trie_destroy(Folds),
    trie_destroy(Tables).

%   strong_within(+Ctx, +M, +Key, +Ids, +Moved, +R): the knapsack bound
%   (strong_lower/5, computed once per key) is at most R.
strong_within(Ctx, M, Key, Ids, Moved, R) :-
    (   (   arg(10, Ctx, none)
        ;   arg(9, M, off)
        )
    ->  true
    ;   arg(6, M, Strong),
        (   trie_lookup(Strong, Key, H)
        ->  true
        ;   arg(7, M, Folds),
            strong_lower(Ctx, Ids, Moved, Folds, H),
            trie_insert(Strong, Key, H)
        ),
        H \== inf,
        H =< R
    ).

%   search_context(+SC, +Goal, +Target, +M, +Ids0, -Ctx, -H0): the pair
%   context towards Target and the larger of both bounds at Ids0 (`inf`
%   when either proves Target out of reach): the ways' bound of
%   qgolog_blocks_lexical_bound and the knapsack that counts the last
%   put.  The search keeps the knapsack bound (plain, computed per
%   situation) where the start's knapsack choice destroys blocks or where
%   it is above the ways' bound at the start (it then prunes more);
%   elsewhere the ways' bound is as strong and the knapsack would cost
%   milliseconds per situation, so Ctx is without it.  From 8 columns on,
%   towards a closeness other than the goal's (closeness_bound/6's,
%   whose length the first budget has already), only the plain knapsack
%   over every closeness (closeness_bound/6's, its folds already in the
%   memory) is asked at the start, whether its best choice destroys
%   blocks: it
%   then prunes the search (goals mostly zero from many large or medium
%   columns: e.g. 12 columns, 67 moves, more than 13 s -> 0.2 s), and
%   elsewhere it is left out (in 1,000 uniform random 12-column cases
%   it changed no budget and no situation expanded).
search_context(SC, Goal, Target, M, Ids0, Ctx, H0) :-
    pair_context(SC, Goal, Target, Ctx0),
    arg(7, M, Folds),
    arg(8, M, Tables),
    state_lower(Ctx0, Tables, Ids0, H1),
    (   on_target(Ctx0, Ids0)
    ->  H2 = 0,
        Destroying = false
    ;   Target \== 0-0,
        arg(1, Ctx0, N),
        N >= 8
    ->  pair_context(SC, Goal, N-inf, CtxAll),  % closeness_bound/6's folds
        strong_best(CtxAll, plain, Ids0, Folds, Best),
        (   Best = _-true
        ->  Destroying = true
        ;   Destroying = false
        ),
        H2 = 0
    ;   strong_best(Ctx0, last_put, Ids0, Folds, Best),
        (   Best == none
        ->  H2 = inf,
            Destroying = false
        ;   Best = k(F, D, L)-Destroying,
            (   F-D == Target
            ->  H2 = L
            ;   H2 = 0
            )
        )
    ),
    (   ( H1 == inf ; H2 == inf )
    ->  H0 = inf,
        Ctx = Ctx0
    ;   H0 is max(H1, H2),
        (   Destroying == true
        ->  (   H2 > H1
            ->  nb_setarg(9, M, on)
            ;   true
            ),
            Ctx = Ctx0
        ;   without_knapsack(Ctx0, Ctx)
        )
    ).

%   closeness_bound(+SC, +Observed, +Goal, +M, +Ids0, -Key): k(F, D, L), a
%   bound on the closeness and length of every plan from Ids0, from the
%   knapsack that counts the last move's put (so it holds for the plans
%   of one move or more), or the closeness of Ids0 itself with 0 moves
%   when that is no worse.  From 8 columns on, where that knapsack over
%   every closeness is slow (its cells grow with the columns), the same
%   knapsack without the last put (every end counted as ending with a
%   put; the start is one of its choices): as strong as
%   qgolog_blocks_plan_bound's bound or more, from the tables of the
%   context (about 10 ms at 12 columns, plan_bound 15).  Where the relay method of
%   qgolog_blocks_optimal_relay applies (every goal zero, a last column
%   on a tie from below), its proven closeness and minimum length, which
%   the other bounds miss by one move.
closeness_bound(SC, Observed, Goal, _, _, Key) :-
    SC = sc(Scale, _, _, _, _, _, _),
    relay_plan(Scale, Observed, Goal, _, Key0),
    !,
    Key = Key0.
closeness_bound(SC, _, Goal, M, Ids0, Key) :-
    length(Goal, N),
    N >= 8,
    !,
    pair_context(SC, Goal, N-inf, Ctx),
    arg(7, M, Folds),
    strong_best(Ctx, plain, Ids0, Folds, k(F, D, L)-_),
    Key = k(F, D, L).
closeness_bound(SC, _, Goal, M, Ids0, Key) :-
    length(Goal, N),
    pair_context(SC, Goal, N-inf, Ctx),
    ids_closeness(Ctx, Ids0, F0-D0),
    arg(7, M, Folds),
    strong_best(Ctx, last_put, Ids0, Folds, Best),
    (   Best = k(F, D, L)-_,
        k(F, D) @< k(F0, D0)
    ->  Key = k(F, D, L)
    ;   Key = k(F0, D0, 0)
    ).

memo_nodes(M, N) :-
    arg(4, M, N).

count_node(M) :-
    arg(4, M, N0),
    N is N0 + 1,
    nb_setarg(4, M, N),
    arg(5, M, Limit),
    (   N > Limit
    ->  throw(qgolog_lexical_node_limit)
    ;   true
    ).

dead_within(M, Key, R) :-
    arg(1, M, Dead),
    trie_lookup(Dead, Key, RDead),
    RDead >= R.

mark_dead(M, Key, R) :-
    arg(1, M, Dead),
    (   trie_lookup(Dead, Key, R0), R0 >= R
    ->  true
    ;   trie_update(Dead, Key, R)
    ).

ok_within(M, Key, R) :-
    arg(2, M, Ok),
    trie_lookup(Ok, Key, ROk),
    ROk =< R.

mark_ok(M, Key, R) :-
    arg(2, M, Ok),
    (   trie_lookup(Ok, Key, R0), R0 =< R
    ->  true
    ;   trie_update(Ok, Key, R)
    ).

%   ---------------------------------------------------------------
%   The search
%   ---------------------------------------------------------------

%   descent(+Ctx, +M, +Ids, +R, -Plan): Plan is the lexically first plan
%   of at most R moves from Ids to the target.
descent(Ctx, M, Ids, R, Plan) :-
    descent(Ctx, M, Ids, none, R, Plan).

%   descent(+Ctx, +M, +Ids, +Moved, +R, -Plan): as descent/5, Moved the
%   columns X-Y of the move that led to Ids (`none` at the start): the
%   bound's tables are then shared with the situation's siblings.
descent(Ctx, M, Ids, Moved, R, Plan) :-
    (   on_target(Ctx, Ids)
    ->  Plan = []
    ;   R > 0,
        state_key(Ctx, Ids, Key),
        \+ dead_within(M, Key, R),
        (   ok_within(M, Key, R)
        ->  true
        ;   arg(8, M, Tables),
            within_budget(Ctx, Tables, Ids, Moved, R),
            strong_within(Ctx, M, Key, Ids, Moved, R)
        ->  true
        ;   mark_dead(M, Key, R),
            fail
        ),
        count_node(M),
        R1 is R - 1,
        column_types(Ctx, Ids, Types),
        numbered(Ids, Types, 1, Cols),
        arg(3, Ctx, TakeT),
        (   single_way(Ctx, Ids, Way0)
        ->  Way = Way0
        ;   Way = none
        ),
        (   first_move(Cols, Cols, TakeT, Ctx-Way, M, Ids, R1, [], found(Move, Plan1))
        ->  mark_ok(M, Key, R),
            Plan = [Move|Plan1]
        ;   mark_dead(M, Key, R),
            nb_setarg(9, M, on),
            fail
        )
    ).

numbered([], [], _, []).
numbered([Id|Ids], [T|Ts], I, [c(I, Id, T)|Cs]) :-
    I1 is I + 1,
    numbered(Ids, Ts, I1, Cs).

%   first_move(+Xs, +Cols, +TakeT, +Ctx, +M, +Ids, +R1, +Tried, -Result):
%   the first move from a column of Xs, in lexical order, after which a
%   plan of R1 moves exists (Result = found(Move, Plan)); moves between
%   the same kinds of columns as one in Tried are not searched again.
first_move([c(X, IdX, TX)|Xs], Cols, TakeT, CW, M, Ids, R1, Tried0, Result) :-
    arg(IdX, TakeT, Next),
    (   Next > 0,
        \+ takes_refuted(CW, M, Cols, X, TX, IdX, Next, R1)
    ->  try_to(Cols, X, TX, CW, M, Ids, R1, Tried0, Result0)
    ;   Result0 = none(Tried0)
    ),
    (   Result0 = none(Tried1)
    ->  first_move(Xs, Cols, TakeT, CW, M, Ids, R1, Tried1, Result)
    ;   Result = Result0
    ).

%   takes_refuted(+CW, +M, +Cols, +X, +TX, +IdX, +Next, +R1): from 8
%   columns on, every move out of column X (whose belief Next after the
%   take) is proven more than R1 moves from the target at once
%   (takes_excluded/5), before its moves are tried one by one.
takes_refuted(Ctx-_, M, Cols, X, TX, IdX, Next, R1) :-
    arg(1, Ctx, N),
    N >= 8,
    arg(8, M, Tables),
    TX1 is TX - IdX + Next,
    other_column_codes(Cols, X, Others0),
    (   2 * X =< N + 1
    ->  Others = Others0
    ;   reverse(Others0, Others)
    ),
    takes_excluded(Ctx, Tables, Others, TX1, R1).

other_column_codes([], _, []).
other_column_codes([c(I, _, T)|Cols], X, Others) :-
    (   I =:= X
    ->  Others = Others1
    ;   Others = [T|Others1]
    ),
    other_column_codes(Cols, X, Others1).

try_to([], _, _, _, _, _, _, Tried, none(Tried)).
try_to([c(Y, _, TY)|Ys], X, TX, CW, M, Ids, R1, Tried0, Result) :-
    CW = Ctx-Way,
    (   Y =:= X
    ->  try_to(Ys, X, TX, CW, M, Ids, R1, Tried0, Result)
    ;   Pair = TX-TY,
        memberchk(Pair, Tried0)
    ->  try_to(Ys, X, TX, CW, M, Ids, R1, Tried0, Result)
    ;   moved_ids(Ctx, Ids, X, Y, Ids1),
        \+ ( Way \== none,
             child_excluded(Ctx, Way, X, Y, Ids1, R1) ),
        descent(Ctx, M, Ids1, X-Y, R1, Plan1)
    ->  Result = found(move(X, Y), Plan1)
    ;   try_to(Ys, X, TX, CW, M, Ids, R1, [TX-TY|Tried0], Result)
    ).

%   reach(+Ctx, +M, +Ids, +R): some plan of at most R moves reaches the
%   target from Ids.
reach(Ctx, M, Ids, R) :-
    (   on_target(Ctx, Ids)
    ->  true
    ;   R > 0,
        state_key(Ctx, Ids, Key),
        (   ok_within(M, Key, R)
        ->  true
        ;   \+ dead_within(M, Key, R),
            descent(Ctx, M, Ids, R, _)
        )
    ).

%   walk(+Ctx, +M, +Ids, +R, -Plan): Ids is R moves from the target (no
%   fewer); Plan is its lexical-first shortest plan, one move at a time:
%   the lexically first move after which the target is R-1 moves away.
%   Whether a kind of move (the codes of its two columns) does that in a
%   situation is remembered under the situation's key, so the
%   arrangements of a multiset decide it once.
walk(Ctx, M, Ids, R, Plan) :-
    (   R =:= 0
    ->  Plan = []
    ;   state_key(Ctx, Ids, Key),
        column_types(Ctx, Ids, Types),
        numbered(Ids, Types, 1, Cols),
        arg(3, Ctx, TakeT),
        R1 is R - 1,
        once(( member(c(X, IdX, TX), Cols),
               arg(IdX, TakeT, Next),
               Next > 0,
               member(c(Y, _, TY), Cols),
               Y =\= X,
               good_move(Ctx, M, Ids, Key, R1, X-TX, Y-TY, Ids1) )),
        Plan = [move(X, Y)|Plan1],
        walk(Ctx, M, Ids1, R1, Plan1)
    ).

%   good_move(+Ctx, +M, +Ids, +Key, +R1, +X-TX, +Y-TY, -Ids1): after
%   move(X, Y) (Ids1) the target is R1 moves away; known or decided once
%   per situation and kind of move.
good_move(Ctx, M, Ids, Key, R1, X-TX, Y-TY, Ids1) :-
    arg(3, M, Trie),
    arg(6, Ctx, _-Base),
    PairKey is (Key * Base + TX) * Base + TY,
    (   trie_lookup(Trie, PairKey, Good)
    ->  Good == 1,
        moved_ids(Ctx, Ids, X, Y, Ids1)
    ;   moved_ids(Ctx, Ids, X, Y, Ids1),
        (   reach(Ctx, M, Ids1, R1)
        ->  trie_insert(Trie, PairKey, 1)
        ;   trie_insert(Trie, PairKey, 0),
            fail
        )
    ).

prolog:message(error(qgolog(lexical_too_many_columns(N, Max)), _)) -->
    [ 'The search planner (lexical-first) plans at most ~w columns, not ~w: it tries every move between two columns at each step; use --planner optimal for more.'-[Max, N] ].
prolog:message(error(qgolog(lexical_scale_too_large(Top, Max)), _)) -->
    [ 'The search planner (lexical-first) plans on scales up to a top count of ~w, not ~w: its tables grow with the cube of the belief positions; use --planner optimal for this scale.'-[Max, Top] ].
prolog:message(error(qgolog(lexical_beyond_bound(N, F-D, Slack)), _)) -->
    [ 'The search planner (lexical-first) found no plan reaching its lower bound on the closest situation (~w failing columns, distance ~w) within ~w moves more than its bound on their length, and the optimal planner cannot give the closest situation of ~w columns here (its exact search takes at most 8); such goals (blocks destroyed at the top of two columns in turn) are beyond both planners at this size.'-[F, D, Slack, N] ].
prolog:message(error(qgolog(lexical_no_plan(Max)), _)) -->
    [ 'Internal error: the lexical planner found no plan of ~w moves, the optimal planner\'s length.'-[Max] ].
