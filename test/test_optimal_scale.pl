:- module(test_optimal_scale, []).

/*  The optimal planner and the success experiment at scale: properties
    that hold for every plan, checked on seeded random cases of many
    columns, against bounds computed here independently of the planner;
    the up-front refusals and time limits of bad input.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/optimal)).
:- use_module(library(qgolog/blocks/brute)).
:- use_module(library(qgolog/blocks/optimal_types)).
:- use_module(library(qgolog/blocks/optimal_destroy)).
:- use_module(library(yall)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/success)).
:- use_module(closeness_oracle).
:- use_module(cli_capture).
:- use_module(tier).
:- use_module(replay_support).

all_goals_hold(Scale, Beliefs, Goal) :-
    maplist(goal_holds(Scale), Beliefs, Goal).

%   The fewest puts (Need) or takes (Give) column by column until its
%   goal holds, walking its own beliefs straight up or down; every plan
%   that reaches the goal has at least max(sum Need, sum Give) moves
%   (each move is one take and one put, and a column must change by at
%   least that much).
straight_bound(Scale, Observed, Goal, Bound) :-
    foldl(column_straight(Scale), Observed, Goal, 0-0, Need-Give),
    Bound is max(Need, Give).

column_straight(Scale, Q, G, N0-T0, N-T) :-
    observed_belief(Scale, Q, B0),
    scale_quality_index(Scale, Q, IQ),
    scale_quality_index(Scale, G, IG),
    (   goal_holds(Scale, B0, G)
    ->  N = N0, T = T0
    ;   IG > IQ
    ->  steps_until(Scale, put, B0, G, 0, K), N is N0 + K, T = T0
    ;   steps_until(Scale, take, B0, G, 0, K), T is T0 + K, N = N0
    ).

steps_until(Scale, Dir, B, G, K0, K) :-
    (   goal_holds(Scale, B, G)
    ->  K = K0
    ;   Dir == put
    ->  belief_after_put(Scale, B, B1),
        K1 is K0 + 1,
        steps_until(Scale, Dir, B1, G, K1, K)
    ;   take_possible(Scale, B),
        belief_after_take(Scale, B, B1),
        K1 is K0 + 1,
        steps_until(Scale, Dir, B1, G, K1, K)
    ).

%   Random counts 0..12, observed; the goal a random permutation of the
%   observed qualities (reachable: the believed blocks are the same).
permutation_case(N, Seed, Scale, Observed, Goal) :-
    set_random(seed(Seed)),
    paper_scale(Scale),
    length(Counts, N),
    maplist([C]>>random_between(0, 12, C), Counts),
    maplist(count_quality(Scale), Counts, Observed),
    random_permutation(Observed, Goal).

%   scale_size(+Quick, +Full, -Size): the sizes of a test in this tier.
scale_size(Quick, Full, Size) :-
    (   tier(full)
    ->  member(Size, Full)
    ;   member(Size, Quick)
    ).

%   Random qualities seen, the goal one quality higher (large stays).
one_higher_case(N, Seed, Scale, Observed, Goal) :-
    set_random(seed(Seed)),
    paper_scale(Scale),
    scale_quality_names(Scale, Names),
    length(Observed, N),
    maplist({Names}/[Q]>>random_member(Q, Names), Observed),
    maplist(one_higher(Names), Observed, Goal).

one_higher(Names, Q, G) :-
    once(nth0(I, Names, Q)),
    length(Names, K),
    J is min(K - 1, I + 1),
    nth0(J, Names, G).

message_line(E, Text) :-
    message_to_codes(E, Codes),
    string_codes(Text, Codes).

message_to_codes(E, Codes) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(codes(Codes0),
                   print_message_lines(current_output, '', Lines)),
    exclude(==(0'\n), Codes0, Codes).

:- begin_tests(optimal_scale).

test(permutation_goals_many_columns,
     [forall(member(N-Seed, [2000-1, 10000-2]))]) :-
    permutation_case(N, Seed, Scale, Observed, Goal),
    optimal_plan(Scale, Observed, Goal, Plan, Reached, Method),
    assertion(Reached == true),
    assertion(Method == monotone),
    replay(Scale, Observed, Plan, Beliefs),
    assertion(all_goals_hold(Scale, Beliefs, Goal)),
    straight_bound(Scale, Observed, Goal, Bound),
    length(Plan, L),
    assertion(L =:= Bound).

%   Every column seen large (at the top), goal small: blocks must be
%   destroyed by puts on a column X at the top, and after the last such
%   put X still comes down by at least 7 (12 -> 5) with takes whose puts
%   land on other columns, not absorbed.  So the others take at least
%   7 (N-1) + 7 and X at least 7: every plan has 7 N + 7 moves or more,
%   and the planner meets it (brute force agrees on 3 columns).
test(one_absorbing_column_many_columns, [forall(member(N, [3, 5000]))]) :-
    paper_scale(Scale),
    length(Observed, N),
    maplist(=(large), Observed),
    length(Goal, N),
    maplist(=(small), Goal),
    optimal_plan(Scale, Observed, Goal, Plan, Reached, Method),
    assertion(Reached == true),
    assertion(Method == absorbing),
    replay(Scale, Observed, Plan, Beliefs),
    assertion(all_goals_hold(Scale, Beliefs, Goal)),
    straight_bound(Scale, Observed, Goal, Straight),
    assertion(Straight =:= 7 * N),
    length(Plan, L),
    assertion(L =:= 7 * N + 7),
    (   N =< 3
    ->  brute_plan(Scale, Observed, Goal, BPlan, true),
        length(BPlan, BL),
        assertion(L =:= BL)
    ;   true
    ).

%   On few columns the same random cases (permutation goals) against
%   brute force, so the straight bound is not all the test knows.
test(permutation_goals_equal_brute_force, [forall(between(1, 12, Seed))]) :-
    permutation_case(4, Seed, Scale, Observed, Goal),
    optimal_plan(Scale, Observed, Goal, Plan, Reached),
    brute_plan(Scale, Observed, Goal, BPlan, BReached),
    assertion(Reached == BReached),
    length(Plan, L),
    length(BPlan, BL),
    assertion(L =:= BL).

%   Every column seen small (position 4), goal large (11..12): a column
%   gives at most 3 blocks (down to 1) and needs 7 to reach its goal, so
%   at most K = floor(3N/10) columns reach it (7K =< 3(N-K)).  The other
%   U = N - K end at distance 3 (1, zero) if they give 3 and 2 if they
%   give less, and the S = 3U - 7K spare blocks let S of them give only 2:
%   D = 3U - S, L = 7K moves (raising one to medium, distance 1, costs 3
%   blocks for one unit of distance).  The planner meets exactly that, at
%   any size.
test(closest_small_to_large_many_columns, [forall(scale_size([65, 3000], [65, 3000, 30000], N))]) :-
    paper_scale(Scale),
    length(Observed, N),
    maplist(=(small), Observed),
    length(Goal, N),
    maplist(=(large), Goal),
    optimal_plan(Scale, Observed, Goal, Plan, Reached, Method),
    assertion(Reached == false),
    assertion(Method == types),
    K is (3 * N) // 10,
    U is N - K,
    S is 3 * U - 7 * K,
    D is 3 * U - S,
    L is 7 * K,
    replay(Scale, Observed, Plan, Beliefs),
    beliefs_closeness(Scale, Goal, Beliefs, F1-D1),
    length(Plan, L1),
    assertion(F1-D1-L1 == U-D-L).

%   Random qualities seen, the goal one quality higher (the believed
%   blocks cannot reach it): the plan is valid, its length and closeness
%   are the key it claims, and that key is the type-level lower bound
%   on every plan (so the plan is optimal).
test(closest_one_higher_many_columns, [forall(scale_size([2000-1], [2000-1, 20000-2], N-Seed))]) :-
    one_higher_case(N, Seed, Scale, Observed, Goal),
    optimal_plan(Scale, Observed, Goal, Plan, Reached, Method),
    assertion(Reached == false),
    assertion(Method == types),
    types_plan(Scale, Observed, Goal, Plan1, Key),
    assertion(Plan1 == Plan),
    types_lower_bound(Scale, Observed, Goal, Bound),
    assertion(Key == Bound),
    replay(Scale, Observed, Plan, Beliefs),
    beliefs_closeness(Scale, Goal, Beliefs, F-D),
    length(Plan, L),
    assertion(k(F, D, L) == Key).

%   Every column seen large, goal zero: a column comes down at most to
%   position 1 (zero; it cannot take there), and there it cannot take a
%   block either (position 2 is a tie, which fails the goal test).  So
%   no column can receive the blocks of the last column that absorbs at
%   the top: at most N - 1 columns reach zero, each with 11 takes, and
%   the last one stays large (distance 3).  The planner answers so at
%   any size, beyond the 64 columns of the per-column proof.
test(destroying_closest_many_columns,
     [forall(scale_size([70], [70, 5000, 50000], N))]) :-
    paper_scale(Scale),
    length(Observed, N),
    maplist(=(large), Observed),
    length(Goal, N),
    maplist(=(zero), Goal),
    optimal_plan(Scale, Observed, Goal, Plan, Reached, Method),
    assertion(Reached == false),
    assertion(Method == destroying),
    replay(Scale, Observed, Plan, Beliefs),
    beliefs_closeness(Scale, Goal, Beliefs, F-D),
    length(Plan, L),
    L0 is 11 * (N - 1),
    assertion(F-D-L == 1-3-L0).

%   Random qualities seen large or medium, goal zero (unreachable: blocks
%   must be destroyed, and every column but one can reach zero): the
%   plan is valid, its closeness and length are the key it claims, and
%   that key is the destroying lower bound on every plan.
test(destroying_random_many_columns,
     [forall(scale_size([3000-1], [3000-1, 30000-2], N-Seed))]) :-
    set_random(seed(Seed)),
    paper_scale(Scale),
    length(Observed, N),
    maplist([Q]>>random_member(Q, [large, medium]), Observed),
    length(Goal, N),
    maplist(=(zero), Goal),
    optimal_plan(Scale, Observed, Goal, Plan, Reached, Method),
    assertion(Reached == false),
    assertion(Method == destroying),
    destroy_lower_bound(Scale, Observed, Goal, Bound),
    replay(Scale, Observed, Plan, Beliefs),
    beliefs_closeness(Scale, Goal, Beliefs, F-D),
    length(Plan, L),
    assertion(k(F, D, L) == Bound),
    assertion(F =:= 1).

%   Once not covered by a linear proof: 24 columns seen large, 20
%   medium, 20 small, 6 zero, goal zero.  The destroying bound (1 column
%   failing, distance 1, 461 moves) needs the last absorbing column to
%   end on a tie from below, which no plan of its shape meets; the relay
%   method (qgolog_blocks_optimal_relay) proves 462 and meets it.
uncovered_destroying_case(Observed, Goal) :-
    maplist([N-Q, Qs]>>( length(Qs, N), maplist(=(Q), Qs) ),
            [24-large, 20-medium, 20-small, 6-zero], Groups),
    append(Groups, Observed),
    length(Observed, 70),
    length(Goal, 70),
    maplist(=(zero), Goal).

test(destroying_uncovered_relay_beyond_limit) :-
    paper_scale(Scale),
    uncovered_destroying_case(Observed, Goal),
    destroy_lower_bound(Scale, Observed, Goal, k(1, 1, 461)),
    optimal_plan(Scale, Observed, Goal, Plan, Reached, Method),
    assertion(Method-Reached == relay-false),
    length(Plan, L),
    assertion(L =:= 462).

%   A goal that no linear method proves is refused beyond 64 columns
%   with its limit and reason, in one sentence (no such goal turned up
%   in the bench's refusal sweeps: the message is checked alone).
test(words_limit_message) :-
    E = error(qgolog(optimal_limit(words, 70, 64)), _),
    message_line(E, Text),
    assertion(sub_string(Text, _, _, _, "at most 64 columns")),
    assertion(sub_string(Text, _, _, _, "has 70")),
    assertion(sub_string(Text, _, _, 0, ".")).

test(closest_situation_within_limit) :-
    paper_scale(Scale),
    Observed = [small, small, medium, zero],
    Goal = [large, large, large, small],
    optimal_plan(Scale, Observed, Goal, Plan, Reached),
    assertion(Reached == false),
    brute_plan(Scale, Observed, Goal, BPlan, false),
    length(Plan, L),
    length(BPlan, BL),
    assertion(L =:= BL).

:- end_tests(optimal_scale).

:- begin_tests(experiment_multisets).

%   With the optimal planner and every goal the experiment plans and
%   counts once per multiset of column types; the per-pair method gives
%   exactly the same counts.
test(multisets_equal_pairs,
     [forall(member(Opts, [[columns(3), max(4), width(2)],
                           [columns(2), max(6), width(3)],
                           [columns(3), max(3), width(1)]]))]) :-
    experiment_setting([jobs(2)|Opts], S),
    success_experiment(S, [], R),
    qgolog_experiment_success:pairwise_counts(S, optimal(S.scale), factored,
                                              none, Acc, _),
    Acc = acc(Plans, counts(Pairs, All, Cols, Failed, FailedMoves),
              Reached, LengthSum, Bound),
    C = R.counts,
    assertion(R.plans =:= Plans),
    assertion(R.pairs =:= Pairs),
    assertion(C.all =:= All),
    assertion(C.columns == Cols),
    assertion(C.failed =:= Failed),
    assertion(C.failed_moves =:= FailedMoves),
    assertion(C.reached =:= Reached),
    assertion(C.length_sum =:= LengthSum),
    assertion(C.bound =:= Bound).

%   Every arrangement of a multiset puts each of its positions on some
%   column and fills each column from some position.
test(arrangement_weights_sum,
     [forall(member(Key, [[a], [a, a, b], [a, b, b, b, c], [a, a, a, a, a],
                          [a, b, c, d, e]]))]) :-
    qgolog_experiment_success:arrangement_weights(Key, Total, Rows),
    length(Key, C),
    aggregate_all(count, distinct(P, permutation(Key, P)), Distinct),
    assertion(Total =:= Distinct),
    forall(member(Row, Rows),
           ( sum_list(Row, S), assertion(S =:= Total) )),
    numlist(1, C, Js),
    forall(member(J, Js),
           ( aggregate_all(sum(W), ( member(Row, Rows), nth1(J, Row, W) ), S),
             assertion(S =:= Total) )).

test(too_many_plans_counted_not_enumerated) :-
    experiment_setting([columns(100)], S),
    catch(success_experiment(S, [], _), E, true),
    assertion(E = error(qgolog(bad_setting(too_many_plans(_), 50_000_000)), _)),
    message_line(E, Text),
    assertion(sub_string(Text, _, _, _, "50,000,000")).

:- end_tests(experiment_multisets).

:- begin_tests(cli_limits).

test(experiment_columns_100_refused) :-
    cli_run([experiment, success, '--columns', '100', '--no-progress'],
            Status, Out, Err),
    assertion(Status =:= 2),
    assertion(Out == ""),
    split_string(Err, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    assertion(length(Lines, 1)),
    Lines = [Line],
    assertion(sub_string(Line, _, _, _, "more than the 50,000,000")).

%   The full paper setting takes far longer than a tenth of a second on
%   any machine; the limit stops it with one sentence.
test(experiment_time_limit) :-
    findall(T, thread_property(T, status(_)), Before),
    cli_run([experiment, success, '--time-limit', '0.1', '--no-progress'],
            Status, _, Err),
    assertion(Status =:= 2),
    assertion(sub_string(Err, _, _, _, "time limit of 0.1 s")),
    % the worker threads are stopped, none is left running (a stopped
    % worker may still be unwinding for a moment: wait for it, up to 60 s)
    threads_back_to(Before, 1200, After),
    assertion(After == Before).

test(solve_time_limit_bad_value) :-
    cli_run([solve, '--initial', '1,2', '--goal', 'S,S', '--time-limit', '0'],
            Status, _, Err),
    assertion(Status =:= 2),
    assertion(sub_string(Err, _, _, _, "--time-limit must be a positive")).

test(solve_time_limit_not_hit) :-
    cli_run([solve, '--initial', '7,2,0,11,6', '--goal', 'S,S,M,M,S',
             '--planner', optimal, '--time-limit', '60', '--format', json],
            Status, Out, _),
    assertion(Status =:= 0),
    assertion(sub_string(Out, _, _, _, "\"reached\":true")).

test(solve_closest_beyond_64_columns) :-
    answered_unreached([70-1], [70-'L']).

test(solve_destroying_beyond_64_columns) :-
    answered_unreached([70-12], [70-'Z']).

test(solve_relay_beyond_64_columns) :-
    answered_unreached([24-12, 20-8, 20-4, 6-0], [70-'Z']).

:- end_tests(cli_limits).

%   answered_unreached(+InitialRuns, +GoalRuns): `solve --planner optimal`
%   of the scenario of those runs (repeated_flag/2) exits 0 with a plan
%   that does not reach the goal.
answered_unreached(InitialRuns, GoalRuns) :-
    repeated_flag(InitialRuns, Initial),
    repeated_flag(GoalRuns, Goal),
    cli_run([solve, '--initial', Initial, '--goal', Goal, '--planner', optimal,
             '--format', json],
            Status, Out, _),
    assertion(Status =:= 0),
    assertion(sub_string(Out, _, _, _, "\"reached\":false")).

%   repeated_flag(+Runs, -Flag): the comma-separated value of a flag made
%   of Runs N-X (N times X).
repeated_flag(Runs, Flag) :-
    maplist([N-X, Xs]>>( length(Xs, N), maplist(=(X), Xs) ), Runs, Groups),
    append(Groups, Values),
    atomic_list_concat(Values, ',', Flag).

threads_back_to(Before, Tries, After) :-
    findall(T, thread_property(T, status(_)), Now),
    (   ( Now == Before ; Tries =< 0 )
    ->  After = Now
    ;   sleep(0.05),
        Tries1 is Tries - 1,
        threads_back_to(Before, Tries1, After)
    ).
