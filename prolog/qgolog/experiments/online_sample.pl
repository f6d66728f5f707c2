:- module(qgolog_experiment_online,
          [ online_experiment/3,        % +Setting, +Options, -Result
            online_pairs/3,             % +Setting, +Options, -Pairs
            wilson_interval/4,          % +Successes, +N, -Low, -High
            mean_interval/5,            % +Sum, +SumSquares, +N, -Low, -High
            full_knowledge_moves/4,     % +Scale, +Counts, +Goal, -Moves
            online_report/3,            % +Format, +Result, +Stream
            chunks/3,                   % +List, +Jobs, -Chunks
            chunks_of/3                 % +List, +Size, -Chunks
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The online robot over a setting's (configuration, goal) pairs

`qgolog experiment success --planner online` runs the sensing robot of
qgolog_blocks_online on (true configuration, goal) pairs of an experiment
setting (qgolog_experiment_setting): every pair when the setting has at
most 20,000 of them (exact), else a sample of `sample(N)` pairs drawn
uniformly, with replacement, from all of the setting's pairs with the
seed `seed(S)`.  A pair is a configuration of counts 0..Max per column
and a goal vector of the setting (with `goals:all` every vector of
qualities; with `goals:N` one of its N sampled vectors), so a uniform
pair has each column's count uniform on 0..Max and the goal uniform
over the setting's goal vectors, independently.

Each run is seeded for its sensor (noise `noise(E)`) with a seed made
from the experiment's seed and the pair's number, so the result does not
depend on the number of jobs.  The runs are split in chunks over
`Setting.jobs` threads (workers_run/2), each chunk with one golog domain
of its own.

Figures (per pair): all columns achieved, each column achieved, the
full-knowledge bound (the goal is achievable by some redistribution of
the true blocks: sum of goal lows =< total =< sum of goal highs),
achieved among achievable pairs, the stopping reasons; mean moves,
failed moves and observations over all pairs and over the achievable
ones, and over the achievable ones the mean full-knowledge minimum of
moves (full_knowledge_moves/4).

A figure is random when the pairs are sampled or the sensor is noisy;
then it has a 95% confidence interval: the Wilson score interval for a
fraction (wilson_interval/4) and the normal interval mean +- 1.96 s/sqrt(n)
for a mean (mean_interval/5).  An exhaustive noiseless run is exact and
its interval is the value itself.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(yall)).
:- use_module(library(random)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/experiments/workers)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/interval), [quality_bounds/4]).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/golog/domain), [domain_unload/1]).
:- use_module(library(qgolog/blocks/online)).
:- use_module(library(qgolog/blocks/sim_env), [uniform_next/3]).

:- multifile prolog:message//1.

%   The most pairs run one by one without --sample.
max_exact_pairs(20_000).

%   The 0.975 quantile of the standard normal distribution.
z95(1.959963984540054).

%!  online_experiment(+Setting:dict, +Options:list, -Result:dict) is det.
%
%   Run the online robot on the pairs of Setting (online_pairs/3).
%   Options: `sample(N)` (default: every pair), `noise(E)` (default 0),
%   `online_model(M)` (`interval`, `probability` or `default`: probability
%   when E > 0, else interval; by default the setting's model, `default`
%   for `paper`), `confidence(C)` (0.99), `observe_cost(C)`
%   (0.05), `max_steps(N)` (100), `progress(Bool)` (false).  Result is a
%   dict of counts and sums (online_report/3 prints it).
%
%   @error qgolog(online_too_many(Pairs, Limit)) for a setting too large to
%   run every pair, without sample(N); qgolog(bad_sample(N)).

online_experiment(Setting, Options, Result) :-
    must_be(dict, Setting),
    option(noise(Noise), Options, 0),
    noise_value(Noise, E),
    (   get_dict(model, Setting, SM), SM \== paper
    ->  DefaultModel = SM
    ;   DefaultModel = default
    ),
    option(online_model(Model0), Options, DefaultModel),
    must_be(oneof([default, interval, probability]), Model0),
    (   Model0 == default
    ->  online_default_model(_{noise:E}, Model)
    ;   Model = Model0
    ),
    option(confidence(Confidence), Options, 0.99),
    confidence_value(Confidence, _),
    option(observe_cost(Cost), Options, 0.05),
    (   number(Cost), Cost >= 0
    ->  true
    ;   throw(error(qgolog(bad_observe_cost(Cost)), _))
    ),
    option(max_steps(MaxSteps), Options, 100),
    must_be(nonneg, MaxSteps),
    option(progress(When), Options, false),
    progress_wanted(When, Progress),
    online_pairs(Setting, Options, Pairs),
    length(Pairs, NPairs),
    (   option(sample(_), Options)
    ->  Sampled = true
    ;   Sampled = false
    ),
    Run = run(Setting.scale, Model, E, Confidence, Cost, MaxSteps, Setting.seed),
    get_time(T0),
    statistics(process_cputime, C0),
    chunks(Pairs, Setting.jobs, Chunks),
    length(Chunks, NChunks),
    flag(qgolog_online_chunks_done, _, 0),
    maplist(chunk_goal(Run, Progress, NChunks), Chunks, Accs, Goals),
    workers_run(Setting.jobs, Goals),
    empty_acc(Setting.columns, Acc0),
    foldl(acc_sum, Accs, Acc0, Acc),
    get_time(T1),
    statistics(process_cputime, C1),
    Seconds is T1 - T0,
    Cpu is C1 - C0,
    (   ( Sampled == true ; E > 0 )
    ->  Random = true
    ;   Random = false
    ),
    ConfF is float(Confidence),
    EF is float(E),
    Result = online{setting:Setting, pairs:NPairs, sampled:Sampled,
                    random:Random, model:Model, noise:EF,
                    confidence:ConfF, observe_cost:Cost,
                    max_steps:MaxSteps, acc:Acc, seconds:Seconds,
                    cpu_seconds:Cpu}.

chunk_goal(Run, Progress, NChunks, Chunk, Acc,
           qgolog_experiment_online:chunk_acc(Run, Progress, NChunks, Chunk, Acc)).

%   About 20 chunks per job, for load balance and progress.
%!  chunks(+List, +Jobs:integer, -Chunks:list(list)) is det.
%
%   List cut into consecutive chunks, about 20 per job, for load balance
%   and progress (shared with qgolog_experiment_success).
%
%!  chunks_of(+List, +Size:integer, -Chunks:list(list)) is det.
%
%   List cut into consecutive chunks of Size elements (the last may be
%   shorter).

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

%!  online_pairs(+Setting:dict, +Options:list, -Pairs:list) is det.
%
%   The pairs of the experiment, each `pair(I, Counts, Goal)` numbered
%   from 1: with `sample(N)` N pairs drawn uniformly from the setting's
%   pairs with Setting.seed (Park-Miller, as the simulated sensor), else
%   every pair (configurations in standard order, each with every goal).
%
%   @error qgolog(online_too_many(Pairs, Limit)); qgolog(bad_sample(N)).

online_pairs(Setting, Options, Pairs) :-
    setting_goal_list(Setting, Goals),
    length(Goals, NG),
    Max = Setting.max,
    C = Setting.columns,
    (   option(sample(N), Options)
    ->  (   integer(N), N >= 1
        ->  true
        ;   throw(error(qgolog(bad_sample(N)), _))
        ),
        GoalTable =.. [goals|Goals],
        X0 is 1 + ((Setting.seed * 48271 + 11) mod 2147483646),
        numlist(1, N, Is),
        foldl(sample_pair(C, Max, NG, GoalTable), Is, Pairs, X0, _)
    ;   Total is (Max + 1) ^ C * NG,
        max_exact_pairs(Limit),
        (   Total =< Limit
        ->  true
        ;   throw(error(qgolog(online_too_many(Total, Limit)), _))
        ),
        length(Template, C),
        findall(Counts-Goal,
                ( maplist({Max}/[X]>>between(0, Max, X), Template),
                  Counts = Template,
                  member(Goal, Goals)
                ),
                CGs),
        foldl(number_pair, CGs, Pairs, 1, _)
    ),
    must_be(list, Pairs).

number_pair(Counts-Goal, pair(I, Counts, Goal), I, I1) :-
    I1 is I + 1.

sample_pair(C, Max, NG, GoalTable, I, pair(I, Counts, Goal), X0, X) :-
    length(Counts, C),
    foldl(uniform_count(Max), Counts, X0, X1),
    uniform_index(NG, K, X1, X),
    arg(K, GoalTable, Goal).

uniform_count(Max, N, X0, X) :-
    M is Max + 1,
    uniform_index(M, K, X0, X),
    N is K - 1.

%   uniform_index(+M, -K, +X0, -X): K uniform in 1..M.
uniform_index(M, K, X0, X) :-
    uniform_next(X0, U, X),
    K is min(M, 1 + truncate(U * M)).

%   The setting's goal vectors: every vector of its qualities, or the
%   sampled ones (as qgolog_experiment_success:setting_goals/2).
setting_goal_list(Setting, Goals) :-
    Names = Setting.qualities,
    length(Template, Setting.columns),
    (   Setting.goals == all
    ->  findall(Template, maplist({Names}/[Q]>>member(Q, Names), Template), Goals)
    ;   N = Setting.goals,
        set_random(seed(Setting.seed)),
        length(Goals, N),
        maplist(random_goal(Template, Names), Goals)
    ).

random_goal(Template, Names, Goal) :-
    copy_term(Template, Goal),
    maplist({Names}/[Q]>>random_member(Q, Names), Goal).

%   The accumulator, counts and sums per figure:
%   acc(Pairs, All, Columns, Achievable, AllAchievable,
%       Moves, Failed, Observations,   (each s(Sum, SumOfSquares))
%       AMoves, AObservations, FullMoves,  (over the achievable pairs)
%       Stopped, GoalWrong)
%   Stopped: stops(Goal, Unreachable, Bound, Uncertain);
%   GoalWrong: runs stopped at `goal` with some column not achieved.
empty_acc(Columns, acc(0, 0, Zeros, 0, 0, S, S, S, S, S, S,
                       stops(0, 0, 0, 0), 0)) :-
    length(Zeros, Columns),
    maplist(=(0), Zeros),
    S = s(0, 0).

acc_sum(acc(P1, A1, C1, B1, G1, M1, F1, O1, AM1, AO1, K1, S1, W1),
        acc(P2, A2, C2, B2, G2, M2, F2, O2, AM2, AO2, K2, S2, W2),
        acc(P, A, C, B, G, M, F, O, AM, AO, K, S, W)) :-
    P is P1 + P2,
    A is A1 + A2,
    maplist(plus, C1, C2, C),
    B is B1 + B2,
    G is G1 + G2,
    maplist(sum_sum, [M1, F1, O1, AM1, AO1, K1], [M2, F2, O2, AM2, AO2, K2],
            [M, F, O, AM, AO, K]),
    S1 =.. [stops|X1],
    S2 =.. [stops|X2],
    maplist(plus, X1, X2, X),
    S =.. [stops|X],
    W is W1 + W2.

sum_sum(s(A1, B1), s(A2, B2), s(A, B)) :-
    A is A1 + A2,
    B is B1 + B2.

one(X, s(X, Sq)) :-
    Sq is X * X.

%!  chunk_acc(+Run, +Progress, +NChunks, +Chunk, -Acc) is det.
%
%   The figures of a chunk of pairs (run in a worker thread).

chunk_acc(Run, Progress, NChunks, Chunk, Acc) :-
    Run = run(Scale, _, _, _, _, _, _),
    Chunk = [pair(_, Counts, _)|_],
    length(Counts, C),
    numlist(1, C, Columns),
    empty_acc(C, Acc0),
    setup_call_cleanup(
        online_domain(Columns, Scale, Domain),
        foldl(pair_acc(Run, Domain), Chunk, Acc0, Acc),
        domain_unload(Domain)),
    flag(qgolog_online_chunks_done, D0, D0 + 1),
    progress_line(Progress, D0 + 1, NChunks).

%   progress_wanted(+When, -Bool): `auto` (the CLI's default) shows the
%   progress lines only when standard error is a terminal.
progress_wanted(auto, Progress) :-
    !,
    (   stream_property(user_error, tty(true))
    ->  Progress = true
    ;   Progress = false
    ).
progress_wanted(Progress, Progress) :-
    must_be(boolean, Progress).

progress_line(false, _, _) :-
    !.
progress_line(true, Done0, Total) :-
    Done is Done0,
    Pct is 100 * Done // Total,
    Prev is 100 * (Done - 1) // Total,
    (   Pct // 5 > Prev // 5
    ->  format(user_error, "online experiment: ~w% (~D of ~D chunks)~n",
               [Pct, Done, Total])
    ;   true
    ).

pair_acc(Run, Domain, pair(I, Counts, Goal), Acc0, Acc) :-
    Run = run(Scale, Model, E, Confidence, Cost, MaxSteps, Seed),
    RunSeed is Seed * 1000003 + I,
    Request = _{scale:Scale, goal:Goal, model:Model, noise:E,
                confidence:Confidence, observe_cost:Cost,
                max_steps:MaxSteps, initial:Counts, seed:RunSeed},
    online_simulation(Request, Domain, S),
    maplist(bool_count, S.achieved, Cols),
    (   memberchk(0, Cols)
    ->  All = 0
    ;   All = 1
    ),
    stop_counts(S.stopped, Stops),
    (   S.stopped == goal, All == 0
    ->  Wrong = 1
    ;   Wrong = 0
    ),
    one(S.moves, M),
    one(S.failed, F),
    one(S.observations, O),
    (   full_knowledge_moves(Scale, Counts, Goal, Min)
    ->  B = 1,
        G = All,
        AM = M,
        AO = O,
        one(Min, K)
    ;   B = 0,
        G = 0,
        AM = s(0, 0),
        AO = s(0, 0),
        K = s(0, 0)
    ),
    acc_sum(Acc0, acc(1, All, Cols, B, G, M, F, O, AM, AO, K, Stops, Wrong),
            Acc).

bool_count(true, 1).
bool_count(false, 0).

stop_counts(goal,        stops(1, 0, 0, 0)) :- !.
stop_counts(unreachable, stops(0, 1, 0, 0)) :- !.
stop_counts(uncertain,   stops(0, 0, 0, 1)) :- !.
stop_counts(_,           stops(0, 0, 1, 0)).

%!  full_knowledge_moves(+Scale, +Counts:list(nonneg), +Goal:list(atom), -Moves) is semidet.
%
%   Moves is the fewest moves that bring true Counts into Goal's
%   intervals, knowing the counts; fails when no redistribution can
%   (the total misses the goal's range).  With U the blocks the columns
%   below their goal lack and D those the columns above their goal have
%   too many, every move fills at most one missing block and removes at
%   most one surplus one, so at least max(U, D) moves are needed, and
%   when the total is in range max(U, D) moves suffice (the other side's
%   difference is made up by columns inside their goal with room).

full_knowledge_moves(Scale, Counts, Goal, Moves) :-
    foldl(column_need(Scale), Counts, Goal, t(0, 0, 0, 0, 0), t(Total, Low, High, Up, Down)),
    Total >= Low,
    Total =< High,
    Moves is max(Up, Down).

column_need(Scale, N, G, t(T0, L0, H0, U0, D0), t(T, L, H, U, D)) :-
    quality_bounds(Scale, G, GL, GH),
    T is T0 + N,
    L is L0 + GL,
    H is H0 + GH,
    U is U0 + max(0, GL - N),
    D is D0 + max(0, N - GH).

%!  wilson_interval(+Successes:nonneg, +N:nonneg, -Low:float, -High:float) is det.
%
%   The 95% Wilson score interval of a fraction Successes/N; [0, 1] for
%   N = 0.

wilson_interval(_, 0, 0.0, 1.0) :-
    !.
wilson_interval(K, N, Low, High) :-
    must_be(nonneg, K),
    must_be(positive_integer, N),
    z95(Z),
    P is K / N,
    Z2 is Z * Z,
    D is 1 + Z2 / N,
    Centre is (P + Z2 / (2 * N)) / D,
    Half is Z * sqrt(P * (1 - P) / N + Z2 / (4 * N * N)) / D,
    Low is max(0.0, Centre - Half),
    High is min(1.0, Centre + Half).

%!  mean_interval(+Sum, +SumSquares, +N:nonneg, -Low:float, -High:float) is det.
%
%   The 95% normal interval of a mean from the sum and the sum of
%   squares of N values: mean +- 1.96 s / sqrt(N), s the sample standard
%   deviation (N - 1 in the denominator); the mean itself for N = 1.

mean_interval(_, _, 0, 0.0, 0.0) :-
    !.
mean_interval(Sum, _, 1, Mean, Mean) :-
    !,
    Mean is float(Sum).
mean_interval(Sum, Sq, N, Low, High) :-
    z95(Z),
    Mean is Sum / N,
    Var is max(0, (Sq - Sum * Sum / N) / (N - 1)),
    Half is Z * sqrt(Var / N),
    Low is Mean - Half,
    High is Mean + Half.

                 /*******************************
                 *            REPORT            *
                 *******************************/

%!  online_report(+Format, +Result:dict, +Stream) is det.
%
%   Print an online experiment: `text`, `json` (online_json/2) or `csv`
%   (one header line and one row of values).

online_report(json, Result, Out) :-
    !,
    online_json(Result, Dict),
    json_write_dict(Out, Dict, [width(0)]),
    nl(Out).
online_report(text, Result, Out) :-
    !,
    online_json(Result, J),
    S = Result.setting,
    format(Out, "Experiment success, online robot: ~w columns, counts 0..~w, width ~w.~n",
           [S.columns, S.max, S.width]),
    (   Result.sampled == true
    ->  format(atom(How), '~D pairs sampled uniformly (seed ~w)', [Result.pairs, S.seed])
    ;   format(atom(How), 'all ~D pairs', [Result.pairs])
    ),
    format(Out, "Model ~w, noise ~w, confidence ~w, observation cost ~w, at most ~w steps; ~w.~n",
           [Result.model, Result.noise, Result.confidence, Result.observe_cost,
            Result.max_steps, How]),
    format(Out, "~2f s wall, ~2f s CPU on ~w jobs.~n", [Result.seconds, Result.cpu_seconds, S.jobs]),
    (   Result.random == true
    ->  format(Out, "Intervals: 95%, Wilson score for fractions, normal for means.~n", [])
    ;   format(Out, "Exact figures (every pair, no noise).~n", [])
    ),
    format(Out, "~n  ~w~t~52|~w~t~10+  ~w~n", ['Figure', 'Value', '95% interval']),
    forall(text_row(J, Label, Fig), text_line(Out, Label, Fig)),
    St = J.stopped,
    format(Out, "~nStopped: goal ~D, unreachable ~D, bound ~D, uncertain ~D; stopped at goal but not achieved: ~D.~n",
           [St.goal, St.unreachable, St.bound, St.uncertain, J.goal_not_achieved]).
online_report(csv, Result, Out) :-
    !,
    online_json(Result, J),
    Keys = [all, bound, achieved_given_achievable, mean_moves,
            mean_observations, achievable_mean_moves,
            achievable_mean_observations, full_knowledge_moves],
    findall(H, ( member(K, Keys),
                 member(Suffix, ['', '_low', '_high']),
                 atom_concat(K, Suffix, H) ), Hs),
    append([[columns, max, width, pairs, sampled, model, noise, confidence], Hs,
            [seconds, cpu_seconds]], Header),
    atomic_list_concat(Header, ',', HL),
    format(Out, "~w~n", [HL]),
    S = Result.setting,
    findall(V, ( member(K, Keys),
                 get_dict(K, J, F),
                 F.ci = [Lo, Hi],
                 member(X, [F.value, Lo, Hi]),
                 format(atom(V), '~6f', [X]) ), Vs),
    format(atom(Secs), '~2f', [Result.seconds]),
    format(atom(Cpu), '~2f', [Result.cpu_seconds]),
    append([[S.columns, S.max, S.width, Result.pairs, Result.sampled,
             Result.model, Result.noise, Result.confidence], Vs, [Secs, Cpu]], Cells),
    atomic_list_concat(Cells, ',', Line),
    format(Out, "~w~n", [Line]).
online_report(Format, _, _) :-
    must_be(oneof([text, json, csv]), Format).

text_row(J, 'All columns achieved', J.all).
text_row(J, Label, F) :-
    nth1(I, J.columns, F),
    format(atom(Label), 'Column ~w achieved', [I]).
text_row(J, 'Goal achievable (full-knowledge bound)', J.bound).
text_row(J, 'Achieved among achievable pairs', J.achieved_given_achievable).
text_row(J, 'Mean moves', J.mean_moves).
text_row(J, 'Mean failed moves', J.mean_failed_moves).
text_row(J, 'Mean observations', J.mean_observations).
text_row(J, 'Achievable pairs: mean moves', J.achievable_mean_moves).
text_row(J, 'Achievable pairs: mean observations', J.achievable_mean_observations).
text_row(J, 'Achievable pairs: full-knowledge minimum moves', J.full_knowledge_moves).

text_line(Out, Label, F) :-
    F.ci = [Lo, Hi],
    format(Out, "  ~w~t~52|~6f~t~10+  [~4f, ~4f]~n", [Label, F.value, Lo, Hi]).

%   online_json(+Result, -Dict): every fraction and mean as
%   `{"value": V, "ci": [Low, High]}`, fractions also with `count` and
%   `of`.
online_json(R, J) :-
    R.acc = acc(P, All, Cols, B, G, M, F, O, AM, AO, K,
                stops(SG, SUn, SB, SUc), Wrong),
    Random = R.random,
    fraction_json(Random, All, P, JAll),
    maplist({Random, P}/[X, Y]>>fraction_json(Random, X, P, Y), Cols, JCols),
    Sampled = R.sampled,
    fraction_json(Sampled, B, P, JB),
    fraction_json(Random, G, B, JG),
    mean_json(Random, M, P, JM),
    mean_json(Random, F, P, JF),
    mean_json(Random, O, P, JO),
    mean_json(Random, AM, B, JAM),
    mean_json(Random, AO, B, JAO),
    mean_json(Sampled, K, B, JK),
    S = R.setting,
    J = _{setting:_{columns:S.columns, max:S.max, width:S.width,
                    qualities:S.qualities, goals:S.goals, seed:S.seed,
                    jobs:S.jobs, planner:online},
          pairs:P, sampled:R.sampled, exact:Exact, model:R.model,
          noise:R.noise, confidence:R.confidence,
          observe_cost:R.observe_cost, max_steps:R.max_steps,
          interval:"95%: Wilson score (fractions), normal (means)",
          all:JAll, columns:JCols, bound:JB,
          achieved_given_achievable:JG,
          mean_moves:JM, mean_failed_moves:JF, mean_observations:JO,
          achievable_mean_moves:JAM, achievable_mean_observations:JAO,
          full_knowledge_moves:JK,
          stopped:_{goal:SG, unreachable:SUn, bound:SB, uncertain:SUc},
          goal_not_achieved:Wrong,
          seconds:R.seconds, cpu_seconds:R.cpu_seconds},
    (   Random == true
    ->  Exact = false
    ;   Exact = true
    ).

fraction_json(Random, K, N, _{value:V, ci:[Lo, Hi], count:K, of:N}) :-
    (   N =:= 0
    ->  V = 0.0
    ;   V is K / N
    ),
    (   Random == true
    ->  wilson_interval(K, N, Lo, Hi)
    ;   Lo = V,
        Hi = V
    ).

mean_json(Random, s(Sum, Sq), N, _{value:V, ci:[Lo, Hi]}) :-
    (   N =:= 0
    ->  V = 0.0
    ;   V is Sum / N
    ),
    (   Random == true
    ->  mean_interval(Sum, Sq, N, Lo, Hi)
    ;   Lo = V,
        Hi = V
    ).

prolog:message(error(qgolog(online_too_many(Pairs, Limit)), _)) -->
    [ 'The setting has ~D (configuration, goal) pairs, more than the ~D the online robot runs one by one; sample them with --sample N --seed S.'-[Pairs, Limit] ].
prolog:message(error(qgolog(bad_sample(N)), _)) -->
    [ 'The sample size (--sample) must be a positive integer (got ~q).'-[N] ].
