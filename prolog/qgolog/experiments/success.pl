:- module(qgolog_experiment_success,
          [ success_experiment/3,       % +Setting, +Options, -Result
            setting_planner/2,          % +Setting, -Planner
            planner_plan/5,             % +Planner, +Observed, +Goal, -Plan, -Reached
            setting_observations/2,     % +Setting, -ObservedList
            setting_goals/2,            % +Setting, -GoalList
            quality_box/3,              % +Scale, +Qualities, -Boxes
            result_fraction/3           % +Result, +Key, -Fraction
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Exact success rates over all scenarios

success_experiment/3 counts, over every initial configuration of true
counts (0..Max per column) and every goal vector of qualities (or a seeded
sample of them), the (initial, goal) pairs in which the robot's plan,
run open loop in the simulated world, brings all columns (and each
column) into their goal intervals, in which the planner believes it
reaches the goal, and in which some move fails; with the mean plan length
and the full-knowledge bound (the goal is achievable by some
redistribution of the true blocks: sum of lows =< total =< sum of highs).

An open-loop plan depends only on the observed qualities and the goal, so
the experiment plans once per (observation, goal) pair and counts the
true configurations of the observation's box exactly
(qgolog_experiment_count:plan_counts/4).  The paper's setting, 5 columns with
0..12 blocks and 4 qualities, is 13^5 * 4^5 = 380,204,032 pairs from
4^5 * 4^5 = 1,048,576 plans.  The `online` planner is the sensing robot
of qgolog_blocks_online, run pair by pair (or on a uniform sample of the
pairs) by qgolog_experiment_online:online_experiment/3, to which
success_experiment/3 hands a setting with that planner; its result has
other figures (intervals, observations).

Work is split in chunks of observations run by `Setting.jobs` threads
(workers_run/2); the chunks' counts are summed.  Counts are integers; the
figures of the result are exact rationals.

Result is a dict

    _{setting:Setting, pairs:P, plans:N, all:F, columns:[F1,...],
      reached:F, failed:F, failed_moves:M, plan_length:L, bound:F,
      seconds:T, planner_used:Name}

with F fractions of the pairs, M the mean number of failed moves and L
the mean plan length (per pair), all rationals; T wall-clock seconds.

Options: `progress(When)` (default false): `true` shows progress on
user_error, `auto` only when user_error is a terminal or the run takes
more than 10 seconds; on a terminal it is one bar that rewrites itself
and is cleared at the end, elsewhere a line every few percent; `method(factored|brute)` (default factored; brute runs every
configuration with qgolog_blocks_world:execute_plan/4, for the tests).
*/

%   Loaded first, before library(yall): qgolog_blocks_optimal has lambdas that
%   capture variables without {X}/, which work only when yall is not yet
%   loaded as it is compiled (no compile-time lambda expansion).
:- if(exists_source(library(qgolog/blocks/optimal))).
:- use_module(library(qgolog/blocks/optimal), []).
:- endif.
:- use_module(library(error)).
:- use_module(library(qgolog/experiments/workers)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(option)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(random)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/world)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/count)).
:- use_module(library(qgolog/experiments/online_sample), [online_experiment/3, chunks/3, chunks_of/3]).

:- multifile prolog:message//1.

%   Guard against settings that cannot be enumerated.
max_plans(50_000_000).

%!  success_experiment(+Setting:dict, +Options:list, -Result:dict) is det.
%
%   Run the experiment of Setting (experiment_setting/2).
%
%   @error qgolog(bad_setting(too_many_plans(N), Limit)) when the setting
%   needs more than Limit = 50 million plans (counted before any is made).
%   @error qgolog(planner_unavailable(Name, Why)) when the planner's
%   module cannot be loaded.

success_experiment(Setting, Options, Result) :-
    is_dict(Setting),
    Setting.planner == online,
    !,
    online_experiment(Setting, Options, Result).
success_experiment(Setting, Options, Result) :-
    must_be(dict, Setting),
    option(progress(ProgressWhen), Options, false),
    must_be(oneof([true, false, auto]), ProgressWhen),
    option(method(Method), Options, factored),
    must_be(oneof([factored, brute]), Method),
    setting_plan_count(Setting, Plans),
    max_plans(MaxPlans),
    (   Plans =< MaxPlans
    ->  true
    ;   throw(error(qgolog(bad_setting(too_many_plans(Plans), MaxPlans)), _))
    ),
    setting_planner(Setting, Planner0),
    get_time(T0),
    progress_mode(ProgressWhen, T0, Progress),
    (   Planner0 = optimal(_),
        Setting.goals == all,
        Method == factored
    ->  multiset_counts(Setting, Progress, Acc, Planner)
    ;   Planner0 = search(_, _),
        Setting.goals == all,
        Method == factored
    ->  lexical_class_counts(Setting, Planner0, Progress, Acc),
        Planner = Planner0
    ;   pairwise_counts(Setting, Planner0, Method, Progress, Acc, Planner)
    ),
    get_time(T1),
    Seconds is T1 - T0,
    acc_result(Acc, Setting, Planner, Seconds, Result).

%!  setting_plan_count(+Setting, -Plans:integer) is det.
%
%   The number of (observation, goal) pairs of Setting, each one plan:
%   K^C observations times K^C goals (or the sampled number), K
%   qualities and C columns; computed without enumerating them.

setting_plan_count(Setting, Plans) :-
    length(Setting.qualities, K),
    NO is K ^ Setting.columns,
    (   Setting.goals == all
    ->  NG = NO
    ;   NG = Setting.goals
    ),
    Plans is NO * NG.

%   Every (observation, goal) pair planned (or, for the optimal planner,
%   looked up by its multiset) and counted on its own.
pairwise_counts(Setting, Planner0, Method, Progress, Acc, Planner) :-
    setting_observations(Setting, Observations),
    setting_goals(Setting, Goals0),
    length(Observations, NO),
    length(Goals0, NG),
    Plans is NO * NG,
    Scale = Setting.scale,
    maplist(goal_entry(Scale), Goals0, Goals),
    symmetric_plans(Planner0, Observations, Goals0, Setting.jobs, Progress,
                    Planner),
    chunks(Observations, Setting.jobs, Chunks),
    Ctx = ctx(Scale, Planner, Method, Goals, Queue),
    maplist(chunk_goal(Ctx, Setting.columns), Chunks, Counts, Work),
    setup_call_cleanup(progress_start(Plans, Progress, Queue, Printer),
                       workers_run(Setting.jobs, Work),
                       ( progress_stop(Queue, Printer),
                         progress_clear(Progress) )),
    empty_acc(Setting.columns, Acc0),
    foldl(acc_sum, Counts, Acc0, Acc).

chunk_goal(Ctx, Columns, Chunk, Acc,
           qgolog_experiment_success:chunk_counts(Ctx, Columns, Chunk, Acc)).

%!  setting_observations(+Setting, -ObservedList) is det.
%
%   Every vector of qualities the robot may see, in standard order.

setting_observations(Setting, Observations) :-
    length(Template, Setting.columns),
    Names = Setting.qualities,
    findall(Template, maplist({Names}/[Q]>>member(Q, Names), Template), Observations).

%!  setting_goals(+Setting, -GoalList) is det.
%
%   All goal vectors (`goals:all`), or N vectors drawn uniformly (with
%   replacement) with the random generator seeded by `Setting.seed`.

setting_goals(Setting, Goals) :-
    (   Setting.goals == all
    ->  setting_observations(Setting, Goals)
    ;   N = Setting.goals,
        set_random(seed(Setting.seed)),
        length(Goals, N),
        length(Template, Setting.columns),
        Names = Setting.qualities,
        maplist(random_goal(Template, Names), Goals)
    ).

random_goal(Template, Names, Goal) :-
    copy_term(Template, Goal),
    maplist({Names}/[Q]>>random_member(Q, Names), Goal).

%!  quality_box(+Scale, +Qualities:list(atom), -Boxes:list) is det.
%
%   The interval `Low-High` of each quality.

quality_box(Scale, Qualities, Boxes) :-
    maplist({Scale}/[Q, L-H]>>scale_quality_interval(Scale, Q, L, H), Qualities, Boxes).

goal_entry(Scale, Goal, g(Goal, Box, Low, High)) :-
    quality_box(Scale, Goal, Box),
    foldl([L-H, L0-H0, L1-H1]>>(L1 is L0 + L, H1 is H0 + H), Box, 0-0, Low-High).

%!  setting_planner(+Setting, -Planner) is det.
%
%   The planner term planner_plan/5 runs: `optimal(Scale)`,
%   `search(Scale, Context)` (the paper's lexical-first planner,
%   qgolog_blocks_lexical), `brute(Scale)` (the brute-force oracle that
%   returns the same plans) or `robust(Model, Scale)`.
%
%   @error qgolog(planner_unavailable(Name, Why)).

setting_planner(Setting, Planner) :-
    Scale = Setting.scale,
    planner_for(Setting.planner, Setting.model, Scale, Planner).

planner_for(optimal, _, Scale, optimal(Scale)) :-
    load_planner(optimal, library(qgolog/blocks/optimal)).
planner_for(robust, Model, Scale, robust(Model, Scale)) :-
    load_planner(robust, library(qgolog/blocks/robust)).
planner_for(brute, _, Scale, brute(Scale)) :-
    load_planner(brute, library(qgolog/blocks/brute)).
planner_for(search, _, Scale, search(Scale, Context)) :-
    load_planner(search, library(qgolog/blocks/lexical)),
    qgolog_blocks_lexical:lexical_context(Scale, Context).

load_planner(Name, Library) :-
    catch(use_module(Library), E, true),
    (   var(E)
    ->  true
    ;   E = error(existence_error(source_sink, _), _)
    ->  throw(error(qgolog(planner_unavailable(Name, missing(Library))), _))
    ;   throw(error(qgolog(planner_unavailable(Name, E)), _))
    ).

%!  planner_plan(+Planner, +Observed, +Goal, -Plan, -Reached) is det.
%
%   Plan for one (observation, goal) pair.  Reached is true when the
%   planner believes the goal is reached: the paper's test for the paper
%   model; for `robust(probability, _)` every column's probability of
%   ending in its goal exceeds 1/2 (the paper's test on exact degrees);
%   for `robust(interval, _)` success is guaranteed.

planner_plan(optimal(Scale), Observed, Goal, Plan, Reached) :-
    qgolog_blocks_optimal:optimal_plan(Scale, Observed, Goal, Plan, Reached).
planner_plan(optimal(Scale, Table), Observed, Goal, Plan, Reached) :-
    column_order(Observed, Goal, Key, Order),
    (   get_assoc(Key, Table, CanonicalPlan-Reached)
    ->  true
    ;   canonical_columns(Key, CO, CG),
        qgolog_blocks_optimal:optimal_plan(Scale, CO, CG, CanonicalPlan, Reached)
    ),
    maplist(renumbered_move(Order), CanonicalPlan, Plan).
planner_plan(search(_, Context), Observed, Goal, Plan, Reached) :-
    qgolog_blocks_lexical:lexical_plan_in(Context, Observed, Goal, Plan,
                                          Reached, _).
planner_plan(brute(Scale), Observed, Goal, Plan, Reached) :-
    qgolog_blocks_brute:brute_plan(Scale, Observed, Goal, Plan, Reached).
planner_plan(robust(Model, Scale), Observed, Goal, Plan, Reached) :-
    qgolog_blocks_robust:robust_plan(Scale, Observed, Goal, [], R),
    Plan = R.plan,
    (   Model == interval
    ->  Reached = R.guaranteed
    ;   (   forall(member(P, R.p_column), P > 1r2)
        ->  Reached = true
        ;   Reached = false
        )
    ).

%   Symmetry of the optimal planner.  The problem is the same under any
%   renumbering of the columns, and a minimum-length plan of a renumbered
%   scenario, renumbered back, is a minimum-length plan of the scenario.
%   So the optimal planner is run once per multiset of (observed, goal)
%   column types — 15,504 in the paper's full setting instead of
%   1,048,576 — in parallel, before the counting.  Other planners (the
%   lexical-first ones in particular) are not symmetric and run per pair.
symmetric_plans(optimal(Scale), Observations, Goals, Jobs, Progress,
                optimal(Scale, Table)) :-
    !,
    empty_assoc(Keys0),
    foldl(observation_keys(Goals), Observations, Keys0, KeySet),
    assoc_to_keys(KeySet, Keys),
    length(Keys, NK),
    progress_line(Progress, "planning ~D distinct column multisets", [NK]),
    Size is max(1, NK // 20),
    chunks_of(Keys, Size, KeyChunks),
    foldl(plan_key_chunk(Scale, Jobs, Progress, NK), KeyChunks, PlanChunks,
          0, _),
    append(PlanChunks, Plans),
    pairs_keys_values(Pairs, Keys, Plans),
    list_to_assoc(Pairs, Table).
symmetric_plans(Planner, _, _, _, _, Planner).

%   The optimal planner with every goal: one plan and one count per
%   multiset of (observed, goal) column types, weighted by the pairs that
%   are its arrangements.  The pairs of every goal are all sequences of
%   column types, so a multiset Key with n_t columns of type t is the key
%   of C!/prod(n_t!) of them.  Counting is equivariant under renumbering
%   (a renumbered pair's configurations, runs and outcomes are the
%   canonical ones renumbered), so every figure but the per-column ones
%   is the canonical pair's times that number.  Column j gets, from the
%   canonical position a (the r-th of the n_t columns of type t), the
%   pairs in which that position lands on j: column j of type t with
%   r-1 of the j-1 columns before it of type t, C(j-1, r-1) *
%   C(C-j, n_t-r) ways, times the arrangements of the other types on the
%   other columns.  The figures are exactly those of pairwise_counts/6.
multiset_counts(Setting, Progress, Acc, optimal(Scale)) :-
    Scale = Setting.scale,
    Columns = Setting.columns,
    Jobs = Setting.jobs,
    setting_multisets(Setting, Keys),
    length(Keys, NK),
    progress_line(Progress,
                  "planning and counting ~D distinct column multisets (one plan each)",
                  [NK]),
    Parts is 50 * Jobs,
    dealt(Keys, Parts, Hands),
    maplist(hand_goal(Scale, Columns, Queue), Hands, Accs, Work),
    setup_call_cleanup(progress_start(NK, Progress, Queue, Printer),
                       workers_run(Jobs, Work),
                       ( progress_stop(Queue, Printer),
                         progress_clear(Progress) )),
    empty_acc(Columns, Acc0),
    foldl(acc_sum, Accs, Acc0, Acc).

%   setting_multisets(+Setting, -Keys): every multiset of (observed,
%   goal) column types of the setting, in standard order.
setting_multisets(Setting, Keys) :-
    Names = Setting.qualities,
    findall(O-G, ( member(O, Names), member(G, Names) ), Types0),
    msort(Types0, Types),
    findall(Key, type_multiset(Setting.columns, Types, Key), Keys).

%   type_multiset(+K, +Types, -Key): Key is a sorted list of K elements
%   of Types (with repetition); all of them on backtracking, in order.
type_multiset(0, _, Key) :-
    !,
    Key = [].
type_multiset(K, [T|Ts], Key) :-
    (   Key = [T|Key1],
        K1 is K - 1,
        type_multiset(K1, [T|Ts], Key1)
    ;   type_multiset(K, Ts, Key)
    ).

%   dealt(+List, +N, -Hands): List dealt round-robin into N hands, so
%   that the slow keys (they come in runs) are spread over the hands;
%   the threads take the hands one by one (workers_run/2), so that none
%   waits for another before the end.
dealt(List, N, Hands) :-
    length(Hands0, N),
    maplist(=([]), Hands0),
    foldl(deal_one(N), List, Hands0-0, RevHands-_),
    maplist(reverse, RevHands, Hands).

deal_one(N, X, Hands0-I, Hands-I1) :-
    nth0(I, Hands0, H0, Rest),
    nth0(I, Hands, [X|H0], Rest),
    I1 is (I + 1) mod N.

hand_goal(Scale, Columns, Queue, Keys, Acc,
          qgolog_experiment_success:hand_acc(Scale, Columns, Queue, Keys, Acc)).

%!  hand_acc(+Scale, +Columns, +Queue, +Keys, -Acc) is det.
%
%   The weighted counts of a list of multisets (run in a worker thread);
%   tells the progress Queue (or `none`) how many are done.

hand_acc(Scale, Columns, Queue, Keys, Acc) :-
    empty_acc(Columns, Acc0),
    foldl(key_acc(Scale), Keys, Acc0, Acc),
    length(Keys, N),
    progress_done(Queue, N).

key_acc(Scale, Key, Acc0, Acc) :-
    canonical_columns(Key, Observed, Goal),
    qgolog_blocks_optimal:optimal_plan(Scale, Observed, Goal, Plan, Reached),
    quality_box(Scale, Observed, Boxes),
    goal_entry(Scale, Goal, g(_, GoalBox, Low, High)),
    plan_counts(Boxes, GoalBox, Plan, counts(P1, A1, Cols1, F1, M1)),
    box_sums(Boxes, Sums),
    sums_between(Sums, Low, High, B1),
    length(Plan, Length),
    arrangement_weights(Key, Total, Rows),
    P is P1 * Total,
    A is A1 * Total,
    F is F1 * Total,
    M is M1 * Total,
    (   Reached == true
    ->  R = P
    ;   R = 0
    ),
    L is Length * P,
    B is B1 * Total,
    length(Cols1, NC),
    length(Zeros, NC),
    maplist(=(0), Zeros),
    foldl(weighted_row, Cols1, Rows, Zeros, Cols),
    acc_sum(Acc0, acc(Total, counts(P, A, Cols, F, M), R, L, B), Acc).

weighted_row(Count, Row, Sums0, Sums) :-
    maplist(add_weighted(Count), Row, Sums0, Sums).

add_weighted(Count, W, S0, S) :-
    S is S0 + Count * W.

%   The lexical-first planner (`search`) with every goal.  Its plans are
%   not symmetric in the columns, but the pairs whose column types are
%   arrangements of one multiset are planned together, sharing one
%   search memory (qgolog_blocks_lexical:lexical_class_plans/3), and each
%   arrangement's plan is counted on its own, through the canonical
%   order: a plan renumbered to the multiset's sorted columns is counted
%   once per multiset (counting is equivariant under renumbering), and
%   its per-column counts go back to the arrangement's columns.  Every
%   pair is one arrangement of exactly one multiset, so the figures are
%   exactly those of pairwise_counts/6.
lexical_class_counts(Setting, search(Scale, Context), Progress, Acc) :-
    Columns = Setting.columns,
    Jobs = Setting.jobs,
    setting_multisets(Setting, Keys),
    length(Keys, NK),
    progress_line(Progress,
                  "planning ~D column multisets, every arrangement (lexical-first)",
                  [NK]),
    goal_groups(Keys, Hands),
    maplist(class_hand_goal(Scale, Context, Columns, Queue), Hands, Accs, Work),
    setup_call_cleanup(progress_start(NK, Progress, Queue, Printer),
                       workers_run(Jobs, Work),
                       ( progress_stop(Queue, Printer),
                         progress_clear(Progress) )),
    empty_acc(Columns, Acc0),
    foldl(acc_sum, Accs, Acc0, Acc).

class_hand_goal(Scale, Context, Columns, Queue, Keys, Acc,
                qgolog_experiment_success:class_hand_acc(Scale, Context, Columns,
                                                         Queue, Keys, Acc)).

%!  class_hand_acc(+Scale, +Context, +Columns, +Queue, +Keys, -Acc) is det.
%
%   The counts of every arrangement of a list of multisets, planned by
%   the lexical-first planner (run in a worker thread).

class_hand_acc(Scale, Context, Columns, Queue, Keys, Acc) :-
    empty_acc(Columns, Acc0),
    setup_call_cleanup(
        qgolog_blocks_lexical:lexical_memory_new(Memory),
        foldl(class_acc(Scale, Context, Memory, Queue), Keys, Acc0, Acc),
        qgolog_blocks_lexical:lexical_memory_free(Memory)).

%   goal_groups(+Keys, -Groups): the multisets grouped by the multiset
%   of their goals, whose plans meet in common situations (one search
%   memory per group).
goal_groups(Keys, Groups) :-
    map_list_to_pairs(key_goals, Keys, Tagged),
    keysort(Tagged, Sorted),
    group_pairs_by_key(Sorted, ByGoals),
    pairs_values(ByGoals, Groups).

key_goals(Key, Goals) :-
    pairs_values(Key, Goals0),
    msort(Goals0, Goals).

class_acc(Scale, Context, Memory, Queue, Key, Acc0, Acc) :-
    findall(Arr, distinct_permutation(Key, Arr), Arrs),
    maplist(arrangement_pair, Arrs, Pairs),
    qgolog_blocks_lexical:lexical_class_plans(Context, Memory, Pairs, Plans),
    progress_done(Queue, 1),
    canonical_columns(Key, CO, CG),
    quality_box(Scale, CO, CBoxes),
    goal_entry(Scale, CG, g(_, CGoalBox, Low, High)),
    box_sums(CBoxes, Sums),
    sums_between(Sums, Low, High, Bound),
    empty_assoc(Cache0),
    foldl(arrangement_acc(CBoxes, CGoalBox, Bound), Pairs, Plans,
          Acc0-Cache0, Acc-_).

arrangement_pair(Arr, O-G) :-
    pairs_keys_values(Arr, O, G).

arrangement_acc(CBoxes, CGoalBox, Bound, O-G, Plan-Reached,
                Acc0-Cache0, Acc-Cache) :-
    column_order(O, G, _, Order),
    length(Order, N),
    length(Position, N),
    foldl(inverse_entry(Position), Order, 1, _),
    maplist(renumbered_move(Position), Plan, CPlan),
    (   get_assoc(CPlan, Cache0, CCounts)
    ->  Cache = Cache0
    ;   plan_counts(CBoxes, CGoalBox, CPlan, CCounts),
        put_assoc(CPlan, Cache0, CCounts, Cache)
    ),
    CCounts = counts(P, A, CCols, F, M),
    maplist(column_count(CCols), Position, Cols),
    length(Plan, Length),
    L is Length * P,
    (   Reached == true
    ->  R = P
    ;   R = 0
    ),
    acc_sum(Acc0, acc(1, counts(P, A, Cols, F, M), R, L, Bound), Acc).

%   Position lists, for each column of the arrangement, its position in
%   the canonical order (Order's inverse).
inverse_entry(Position, Column, A, A1) :-
    nth1(Column, Position, A),
    A1 is A + 1.

column_count(CCols, A, C) :-
    nth1(A, CCols, C).

%   distinct_permutation(+Sorted, -Perm): the distinct arrangements of a
%   sorted list, each once, on backtracking.
distinct_permutation([], []) :-
    !.
distinct_permutation(List, [X|Perm]) :-
    sort(List, Distinct),
    member(X, Distinct),
    selectchk(X, List, Rest),
    distinct_permutation(Rest, Perm).

%   arrangement_weights(+Key, -Total, -Rows): Total sequences of column
%   types have the multiset Key; Rows has, per position a of Key, the
%   number of them in which a lands on column j, for j = 1..C.
arrangement_weights(Key, Total, Rows) :-
    length(Key, C),
    clumped(Key, Runs),
    pairs_values(Runs, Ns),
    factorial(C, FC),
    foldl(times_factorial, Ns, 1, Denominator),
    Total is FC // Denominator,
    numlist(1, C, Js),
    foldl(run_rows(C, Total, Js), Ns, Rows, []).

times_factorial(N, D0, D) :-
    factorial(N, FN),
    D is D0 * FN.

run_rows(C, Total, Js, N, Rows0, Rows) :-
    binomial(C, N, B),
    Other is Total // B,
    numlist(1, N, Rs),
    foldl(rank_row(C, N, Other, Js), Rs, Rows0, Rows).

rank_row(C, N, Other, Js, R, [Row|Rows], Rows) :-
    maplist(rank_weight(C, N, Other, R), Js, Row).

rank_weight(C, N, Other, R, J, W) :-
    binomial(J - 1, R - 1, B1),
    binomial(C - J, N - R, B2),
    W is B1 * B2 * Other.

factorial(N, F) :-
    (   N =:= 0
    ->  F = 1
    ;   numlist(1, N, Is),
        foldl(times, Is, 1, F)
    ).

times(I, F0, F) :-
    F is F0 * I.

%   binomial(+N, +K, -B): N choose K (0 when K < 0 or K > N).
binomial(N0, K0, B) :-
    N is N0,
    K is K0,
    (   ( K < 0 ; K > N )
    ->  B = 0
    ;   factorial(N, FN),
        factorial(K, FK),
        NK is N - K,
        factorial(NK, FNK),
        B is FN // (FK * FNK)
    ).

plan_key_chunk(Scale, Jobs, Progress, NK, Keys, Plans, Done0, Done) :-
    (   Jobs > 1
    ->  workers_maplist(canonical_plan(Scale), Keys, Plans)
    ;   maplist(canonical_plan(Scale), Keys, Plans)
    ),
    length(Keys, N),
    Done is Done0 + N,
    Percent is 100 * Done // NK,
    progress_line(Progress, "planned ~D of ~D multisets (~w%)", [Done, NK, Percent]).

observation_keys(Goals, Observed, Keys0, Keys) :-
    foldl(pair_key(Observed), Goals, Keys0, Keys).

pair_key(Observed, Goal, Keys0, Keys) :-
    column_order(Observed, Goal, Key, _),
    put_assoc(Key, Keys0, true, Keys).

canonical_plan(Scale, Key, Plan-Reached) :-
    canonical_columns(Key, Observed, Goal),
    qgolog_blocks_optimal:optimal_plan(Scale, Observed, Goal, Plan, Reached).

%   column_order(+Observed, +Goal, -Key, -Order): Key is the sorted list
%   of the columns' Observed-Goal types; Order lists, for each position of
%   Key, the column (numbered from 1) it came from.
column_order(Observed, Goal, Key, Order) :-
    length(Observed, N),
    numlist(1, N, Columns),
    maplist(typed_column, Observed, Goal, Columns, Typed),
    msort(Typed, Sorted),
    pairs_keys_values(Sorted, Key, Order).

typed_column(O, G, C, (O-G)-C).

canonical_columns(Key, Observed, Goal) :-
    pairs_keys_values(Key, Observed, Goal).

renumbered_move(Order, move(A, B), move(X, Y)) :-
    nth1(A, Order, X),
    nth1(B, Order, Y).

%   The accumulator: acc(Plans, Counts, Reached, LengthSum, Bound).
empty_acc(Columns, acc(0, counts(0, 0, Zeros, 0, 0), 0, 0, 0)) :-
    length(Zeros, Columns),
    maplist(=(0), Zeros).

acc_sum(acc(N1, C1, R1, L1, B1), acc(N2, C2, R2, L2, B2), acc(N, C, R, L, B)) :-
    N is N1 + N2,
    counts_sum(C1, C2, C),
    R is R1 + R2,
    L is L1 + L2,
    B is B1 + B2.

%!  chunk_counts(+Ctx, +Columns, +Chunk, -Acc) is det.
%
%   The counts of a chunk of observations (run in a worker thread).

chunk_counts(Ctx, Columns, Chunk, Acc) :-
    empty_acc(Columns, Acc0),
    empty_assoc(Cache0),
    foldl(observed_counts(Ctx), Chunk, Acc0-Cache0, Acc-_),
    Ctx = ctx(_, _, _, Goals, Queue),
    length(Goals, NG),
    length(Chunk, NO),
    progress_done(Queue, NG * NO).

observed_counts(Ctx, Observed, S0, S) :-
    Ctx = ctx(Scale, _, _, Goals, _),
    quality_box(Scale, Observed, Boxes),
    box_sums(Boxes, Sums),
    foldl(pair_counts(Ctx, Observed, Boxes, Sums), Goals, S0, S).

pair_counts(Ctx, Observed, Boxes, Sums, g(Goal, GoalBox, Low, High),
            Acc0-Cache0, Acc-Cache) :-
    Ctx = ctx(_, Planner, Method, _, _),
    sums_between(Sums, Low, High, Bound),
    Cache = Cache0,
    planner_plan(Planner, Observed, Goal, Plan, Reached),
    method_counts(Method, Boxes, GoalBox, Plan, Counts),
    length(Plan, Length),
    Counts = counts(Pairs, _, _, _, _),
    LengthSum is Length * Pairs,
    Counts = counts(N, _, _, _, _),
    (   Reached == true
    ->  R = N
    ;   R = 0
    ),
    acc_sum(Acc0, acc(1, Counts, R, LengthSum, Bound), Acc).

method_counts(factored, Boxes, GoalBox, Plan, Counts) :-
    plan_counts(Boxes, GoalBox, Plan, Counts).
method_counts(brute, Boxes, GoalBox, Plan, Counts) :-
    plan_counts_brute(Boxes, GoalBox, Plan, Counts).

acc_result(acc(Plans, counts(Pairs, All, Cols, Failed, FailedMoves), Reached,
               LengthSum, Bound),
           Setting, Planner, Seconds, Result) :-
    functor(Planner, PlannerUsed, _),
    Result = _{setting:Setting, pairs:Pairs, plans:Plans,
               all:FAll, columns:FCols, reached:FReached, failed:FFailed,
               failed_moves:FMoves, plan_length:FLength, bound:FBound,
               seconds:Seconds, planner_used:PlannerUsed,
               counts:counts{all:All, columns:Cols, reached:Reached,
                        failed:Failed, failed_moves:FailedMoves,
                        length_sum:LengthSum, bound:Bound}},
    FAll is All rdiv Pairs,
    maplist({Pairs}/[C, F]>>(F is C rdiv Pairs), Cols, FCols),
    FReached is Reached rdiv Pairs,
    FFailed is Failed rdiv Pairs,
    FMoves is FailedMoves rdiv Pairs,
    FLength is LengthSum rdiv Pairs,
    FBound is Bound rdiv Pairs.

%!  result_fraction(+Result, +Key, -Fraction) is det.
%
%   A figure of a result: Key is `all`, `reached`, `failed`, `bound`,
%   `plan_length`, `failed_moves` or `column(I)` (from 1).

result_fraction(Result, column(I), F) :-
    !,
    nth1(I, Result.columns, F).
result_fraction(Result, Key, F) :-
    get_dict(Key, Result, F).

%   Progress: workers send done(Plans) to a queue; a printer thread
%   keeps the count in its arguments and prints every 5 percent.
progress_start(_, none, Queue, _) :-
    !,
    Queue = none.
progress_start(Total, Progress, Queue, Printer) :-
    message_queue_create(Queue),
    thread_create(progress_loop(Queue, Total, Progress, 0, 1), Printer, []).

%   progress_mode(+When, +T0, -Progress): `none`, or show(Tty, Always, T0).
progress_mode(false, _, none).
progress_mode(true, T0, show(Tty, true, T0)) :-
    stderr_tty(Tty).
progress_mode(auto, T0, show(Tty, Tty, T0)) :-
    stderr_tty(Tty).

stderr_tty(Tty) :-
    (   stream_property(user_error, tty(true))
    ->  Tty = true
    ;   Tty = false
    ).

%   One progress report: on a terminal it rewrites the bar line; else
%   a line of its own, if progress was asked for or the run is long.
progress_line(none, _, _) :-
    !.
progress_line(show(Tty, Always, T0), Format, Args) :-
    format(string(Text), Format, Args),
    (   Tty == true
    ->  format(user_error, "\r~w\e[K", [Text]),
        flush_output(user_error)
    ;   (   Always == true
        ;   get_time(T), T - T0 > 10
        )
    ->  format(user_error, "~w~n", [Text])
    ;   true
    ).

%   The bar is cleared when the run ends, so results start on a clean line.
progress_clear(show(true, _, _)) :-
    !,
    format(user_error, "\r\e[K", []),
    flush_output(user_error).
progress_clear(_).

progress_bar(Pct, Bar) :-
    Filled is min(20, Pct // 5),
    Empty is 20 - Filled,
    length(Fs, Filled), maplist(=(0'#), Fs),
    length(Es, Empty), maplist(=(0'-), Es),
    append(Fs, Es, Codes),
    atom_codes(Bar, Codes).

progress_stop(none, _) :-
    !.
progress_stop(Queue, Printer) :-
    thread_send_message(Queue, stop),
    thread_join(Printer, _),
    message_queue_destroy(Queue).

progress_done(none, _) :-
    !.
progress_done(Queue, Work) :-
    N is Work,
    thread_send_message(Queue, done(N)).

progress_loop(Queue, Total, Progress, Done0, Next) :-
    thread_get_message(Queue, Message),
    (   Message = done(N)
    ->  Done is Done0 + N,
        Pct is Done * 100 // Total,
        (   Pct >= Next
        ->  get_time(T),
            arg(3, Progress, T0),
            Elapsed is T - T0,
            Left is Elapsed * (Total - Done) / max(1, Done),
            progress_bar(Pct, Bar),
            progress_line(Progress, "experiment [~w] ~w% (~D of ~D plans), ~1f s, ~1f s left",
                          [Bar, Pct, Done, Total, Elapsed, Left]),
            (   arg(1, Progress, true)
            ->  Next1 is Pct + 1
            ;   Next1 is Pct - Pct mod 5 + 5
            )
        ;   Next1 = Next
        ),
        progress_loop(Queue, Total, Progress, Done, Next1)
    ;   true
    ).

prolog:message(error(qgolog(planner_unavailable(Name, missing(Library))), _)) -->
    !,
    [ 'The ~w planner is not available: ~q is not installed.'-[Name, Library] ].
prolog:message(error(qgolog(planner_unavailable(Name, Why)), _)) -->
    [ 'The ~w planner is not available: loading it raised ~q.'-[Name, Why] ].
