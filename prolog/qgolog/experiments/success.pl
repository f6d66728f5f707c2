:- module(qgolog_experiment_success,
          [ success_experiment/3,       % +Setting, +Options, -Result
            setting_planner/2,          % +Setting, -Planner
            planner_plan/5,             % +Planner, +Observed, +Goal, -Plan, -Reached
            setting_observations/2,     % +Setting, -ObservedList
            setting_goals/2,            % +Setting, -GoalList
            quality_box/3,              % +Scale, +Qualities, -Boxes
            result_fraction/3           % +Result, +Key, -Fraction
          ]).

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
4^5 * 4^5 = 1,048,576 plans.  The `online` planner senses after every
move, so it is run on every true configuration (small settings only);
its plans are cached per (observation, goal) in an assoc threaded
through each worker.

Work is split in chunks of observations run by `Setting.jobs` threads
(concurrent/3); the chunks' counts are summed.  Counts are integers; the
figures of the result are exact rationals.

Result is a dict

    _{setting:Setting, pairs:P, plans:N, all:F, columns:[F1,...],
      reached:F, failed:F, failed_moves:M, plan_length:L, bound:F,
      seconds:T, planner_used:Name}

with F fractions of the pairs, M the mean number of failed moves and L
the mean plan length (per pair), all rationals; T wall-clock seconds.

Options: `progress(Bool)` (default false: a line on user_error every few
percent), `method(factored|brute)` (default factored; brute runs every
configuration with qgolog_blocks_world:execute_plan/4, for the tests).
*/

%   Loaded first, before library(yall): qgolog_blocks_optimal has lambdas that
%   capture variables without {X}/, which work only when yall is not yet
%   loaded as it is compiled (no compile-time lambda expansion).
:- if(exists_source(library(qgolog/blocks/optimal))).
:- use_module(library(qgolog/blocks/optimal), []).
:- endif.
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(option)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(random)).
:- use_module(library(thread)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/world)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/count)).

:- multifile prolog:message//1.

%   Guard against settings that cannot be enumerated.
max_plans(50_000_000).

%!  success_experiment(+Setting:dict, +Options:list, -Result:dict) is det.
%
%   Run the experiment of Setting (experiment_setting/2).
%
%   @error qgolog(bad_setting(too_many_plans(N), _)) when the setting
%   needs more than 50 million plans.
%   @error qgolog(planner_unavailable(Name, Why)) when the planner's
%   module cannot be loaded.

success_experiment(Setting, Options, Result) :-
    must_be(dict, Setting),
    option(progress(Progress), Options, false),
    option(method(Method), Options, factored),
    must_be(oneof([factored, brute]), Method),
    setting_observations(Setting, Observations),
    setting_goals(Setting, Goals0),
    length(Observations, NO),
    length(Goals0, NG),
    Plans is NO * NG,
    max_plans(MaxPlans),
    (   Plans =< MaxPlans
    ->  true
    ;   throw(error(qgolog(bad_setting(too_many_plans(Plans), Plans)), _))
    ),
    setting_planner(Setting, Planner0),
    Scale = Setting.scale,
    maplist(goal_entry(Scale), Goals0, Goals),
    get_time(T0),
    symmetric_plans(Planner0, Observations, Goals0, Setting.jobs, Progress,
                    Planner),
    chunks(Observations, Setting.jobs, Chunks),
    (   Progress == true
    ->  progress_start(Plans, T0, Queue, Printer)
    ;   Queue = none
    ),
    Ctx = ctx(Scale, Planner, Method, Goals, Queue),
    maplist(chunk_goal(Ctx, Setting.columns), Chunks, Counts, Work),
    call_cleanup(concurrent(Setting.jobs, Work, []),
                 progress_stop(Queue, Printer)),
    empty_acc(Setting.columns, Acc0),
    foldl(acc_sum, Counts, Acc0, Acc),
    get_time(T1),
    Seconds is T1 - T0,
    acc_result(Acc, Setting, Planner, Seconds, Result).

chunk_goal(Ctx, Columns, Chunk, Acc,
           qgolog_experiment_success:chunk_counts(Ctx, Columns, Chunk, Acc)).

%   About 20 chunks per job, so that progress and load balance are fine.
chunks(List, Jobs, Chunks) :-
    length(List, N),
    Size is max(1, N // (20 * Jobs)),
    chunks_of(List, Size, Chunks).

chunks_of([], _, []) :-
    !.
chunks_of(List, Size, [Chunk|Chunks]) :-
    length(List, N),
    (   N =< Size
    ->  Chunk = List,
        Chunks = []
    ;   length(Chunk, Size),
        append(Chunk, Rest, List),
        chunks_of(Rest, Size, Chunks)
    ).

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
%   returns the same plans), `robust(Model, Scale)` or `online(Scale)`.
%
%   @error qgolog(planner_unavailable(Name, Why)).

setting_planner(Setting, Planner) :-
    Scale = Setting.scale,
    planner_for(Setting.planner, Setting.model, Scale, Planner).

planner_for(optimal, _, Scale, optimal(Scale)) :-
    load_planner(optimal, library(qgolog/blocks/optimal)).
planner_for(online, _, Scale, online(Scale)) :-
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
planner_plan(online(Scale), Observed, Goal, Plan, Reached) :-
    qgolog_blocks_optimal:optimal_plan(Scale, Observed, Goal, Plan, Reached).
planner_plan(search(Scale, _), Observed, Goal, Plan, Reached) :-
    qgolog_blocks_lexical:lexical_plan(Scale, Observed, Goal, Plan, Reached).
planner_plan(search(Scale, Context, Table), Observed, Goal, Plan, Reached) :-
    column_order(Observed, Goal, Key, Order),
    (   get_assoc(Key, Table, Target)
    ->  true
    ;   canonical_target(Scale, Key, Target)
    ),
    Target = t(CanonicalPlan, Reached, Method),
    maplist(renumbered_move(Order), CanonicalPlan, Best),
    qgolog_blocks_lexical:lexical_plan_in(Context, Observed, Goal, Best, Method,
                                          Plan, _).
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
    (   Progress == true
    ->  format(user_error, "planning ~D distinct column multisets~n", [NK])
    ;   true
    ),
    Size is max(1, NK // 20),
    chunks_of(Keys, Size, KeyChunks),
    foldl(plan_key_chunk(Scale, Jobs, Progress, NK), KeyChunks, PlanChunks,
          0, _),
    append(PlanChunks, Plans),
    pairs_keys_values(Pairs, Keys, Plans),
    list_to_assoc(Pairs, Table).
%   The lexical-first planner (`search`) is not symmetric, but the
%   optimal plan it descends within is: the optimal plans (with their
%   method) are tabled per multiset the same way, and the lexical
%   descent runs per pair (qgolog_blocks_lexical:lexical_plan_in/7).
symmetric_plans(search(Scale, Context), Observations, Goals, Jobs, Progress,
                search(Scale, Context, Table)) :-
    !,
    empty_assoc(Keys0),
    foldl(observation_keys(Goals), Observations, Keys0, KeySet),
    assoc_to_keys(KeySet, Keys),
    length(Keys, NK),
    (   Progress == true
    ->  format(user_error, "planning ~D distinct column multisets~n", [NK])
    ;   true
    ),
    (   Jobs > 1
    ->  concurrent_maplist(canonical_target(Scale), Keys, Targets)
    ;   maplist(canonical_target(Scale), Keys, Targets)
    ),
    pairs_keys_values(Pairs, Keys, Targets),
    list_to_assoc(Pairs, Table).
symmetric_plans(Planner, _, _, _, _, Planner).

canonical_target(Scale, Key, t(Plan, Reached, Method)) :-
    canonical_columns(Key, Observed, Goal),
    qgolog_blocks_optimal:optimal_plan(Scale, Observed, Goal, Plan, Reached,
                                       Method).

plan_key_chunk(Scale, Jobs, Progress, NK, Keys, Plans, Done0, Done) :-
    (   Jobs > 1
    ->  concurrent_maplist(canonical_plan(Scale), Keys, Plans)
    ;   maplist(canonical_plan(Scale), Keys, Plans)
    ),
    length(Keys, N),
    Done is Done0 + N,
    (   Progress == true
    ->  Percent is 100 * Done // NK,
        format(user_error, "planned ~D of ~D multisets (~w%)~n", [Done, NK, Percent])
    ;   true
    ).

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
    (   Planner = online(Scale)
    ->  online_counts(Scale, Observed, Boxes, Goal, GoalBox, Counts,
                      Reached, LengthSum, Cache0, Cache)
    ;   Cache = Cache0,
        planner_plan(Planner, Observed, Goal, Plan, Reached),
        method_counts(Method, Boxes, GoalBox, Plan, Counts),
        length(Plan, Length),
        Counts = counts(Pairs, _, _, _, _),
        LengthSum is Length * Pairs
    ),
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

%   The online robot: sense the qualities, stop if they are the goal,
%   else plan (optimal, cached) and do the first move; at most
%   online_limit/3 moves.  It takes only from columns it has just seen
%   non-empty, so its moves never fail.
online_counts(Scale, Observed, Boxes, Goal, GoalBox, Counts, Reached,
              LengthSum, Cache0, Cache) :-
    cached_plan(Scale, Observed, Goal, _, Reached, Cache0, Cache1),
    length(Boxes, N),
    length(Zeros, N),
    maplist(=(0), Zeros),
    findall(Initial, maplist([L-H, X]>>between(L, H, X), Boxes, Initial),
            Initials),
    foldl(online_config(Scale, Goal, GoalBox), Initials,
          counts(0, 0, Zeros, 0, 0)-0-Cache1, Counts-LengthSum-Cache).

online_config(Scale, Goal, GoalBox, Initial, C0-L0-Cache0, C-L-Cache) :-
    length(Initial, N),
    scale_top_count(Scale, Max),
    Limit is 4 * N * Max,
    online_run(Scale, Goal, Limit, Initial, Final, 0, Moves, 0, Failed,
               Cache0, Cache),
    config_counts(Final, GoalBox, Failed, Counts),
    counts_sum(C0, Counts, C),
    L is L0 + Moves.

online_run(Scale, Goal, Limit, Counts0, Counts, M0, M, F0, F, Cache0, Cache) :-
    observe_counts(Scale, Counts0, Observed),
    (   (   Observed == Goal
        ;   M0 >= Limit
        )
    ->  Counts = Counts0, M = M0, F = F0, Cache = Cache0
    ;   cached_plan(Scale, Observed, Goal, Plan, _, Cache0, Cache1),
        (   Plan = [Move|_]
        ->  execute_move(Move, Counts0, Counts1, Ok),
            M1 is M0 + 1,
            (   Ok == true
            ->  F1 = F0
            ;   F1 is F0 + 1
            ),
            online_run(Scale, Goal, Limit, Counts1, Counts, M1, M, F1, F,
                       Cache1, Cache)
        ;   Counts = Counts0, M = M0, F = F0, Cache = Cache1
        )
    ).

cached_plan(Scale, Observed, Goal, Plan, Reached, Cache0, Cache) :-
    Key = Observed-Goal,
    (   get_assoc(Key, Cache0, Plan-Reached)
    ->  Cache = Cache0
    ;   planner_plan(optimal(Scale), Observed, Goal, Plan, Reached),
        put_assoc(Key, Cache0, Plan-Reached, Cache)
    ).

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
progress_start(Total, T0, Queue, Printer) :-
    message_queue_create(Queue),
    thread_create(progress_loop(Queue, Total, T0, 0, 5), Printer, []).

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

progress_loop(Queue, Total, T0, Done0, Next) :-
    thread_get_message(Queue, Message),
    (   Message = done(N)
    ->  Done is Done0 + N,
        Pct is Done * 100 // Total,
        (   Pct >= Next
        ->  get_time(T),
            Elapsed is T - T0,
            Left is Elapsed * (Total - Done) / max(1, Done),
            format(user_error, "experiment: ~w% (~D of ~D plans), ~1f s, ~1f s left~n",
                   [Pct, Done, Total, Elapsed, Left]),
            Next1 is Pct - Pct mod 5 + 5
        ;   Next1 = Next
        ),
        progress_loop(Queue, Total, T0, Done, Next1)
    ;   true
    ).

prolog:message(error(qgolog(planner_unavailable(Name, missing(Library))), _)) -->
    !,
    [ 'The ~w planner is not available: ~q is not installed.'-[Name, Library] ].
prolog:message(error(qgolog(planner_unavailable(Name, Why)), _)) -->
    [ 'The ~w planner is not available: loading it raised ~q.'-[Name, Why] ].
