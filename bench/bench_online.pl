/*  Benchmark of the online robot (issue 11, items 4 and 5).

    swipl -p library=prolog bench/bench_online.pl [PAIRS [SAMPLE]]

    1. Decisions: on PAIRS (default 100) (configuration, goal) pairs of
       the paper's full setting (5 columns, counts 0..12), drawn
       uniformly with seed 1, it runs the robot against the simulated
       world without noise (interval model) and with noise 0.1
       (probability model), timing every decision of the policy
       (qgolog_blocks_online:agent_decision/2) in CPU time, and prints
       decisions per second, the mean, 95th percentile and largest
       decision time, and which decision was the largest (the pair's
       number in the sample, its true counts and goal, the step).
    2. Experiment: `experiment success --planner online --sample SAMPLE`
       (default 200; 0 skips it) on the full setting, without noise and with noise
       0.1, on 2 jobs: the figures with their 95% intervals, wall and
       CPU time (of the whole process: every thread).

    A benchmark, not a test: it prints figures and checks nothing.
*/

:- initialization(main, main).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(yall)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/online)).
:- use_module(library(qgolog/blocks/sim_env)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/online_sample)).

main(Argv) :-
    (   Argv = [A|Rest], atom_number(A, Pairs)
    ->  true
    ;   Pairs = 100, Rest = []
    ),
    (   Rest = [B|_], atom_number(B, Sample)
    ->  true
    ;   Sample = 200
    ),
    format("## Online robot: decision times (~D pairs of the full setting, seed 1)~n~n", [Pairs]),
    format("~w~t~14|~w~t~28|~w~t~40|~w~t~52|~w~t~64|~w~t~76|~w~t~88|~w~n",
           [noise, model, decisions, 'per s', 'mean ms', 'p95 ms', 'max ms', 'largest at']),
    forall(member(Noise, [0, 0.1]), decision_times(Pairs, Noise)),
    (   Sample > 0
    ->  format("~n## experiment success --planner online --sample ~D (seed 1, 2 jobs)~n~n", [Sample]),
        forall(member(Noise, [0, 0.1]), sample_run(Sample, Noise))
    ;   true
    ).

decision_times(NPairs, Noise) :-
    experiment_setting([planner(online), seed(1)], S),
    online_pairs(S, [sample(NPairs)], Pairs),
    foldl(pair_times(S.scale, Noise), Pairs, Timed0, []),
    append(Timed0, Timed),
    pairs_keys(Timed, Times),
    length(Times, N),
    sum_list(Times, Total),
    msort(Times, Sorted),
    K is max(0, ceiling(0.95 * N) - 1),
    nth0(K, Sorted, P95),
    max_member(Max-at(I, Step), Timed),
    memberchk(pair(I, Counts, Goal), Pairs),
    Mean is Total / N,
    PerS is N / max(Total, 1.0e-9),
    (   Noise =:= 0 -> Model = interval ; Model = probability ),
    atomic_list_concat(Counts, ',', CountsText),
    maplist([Q, C]>>sub_atom(Q, 0, 1, _, C), Goal, Initials),
    atomic_list_concat(Initials, ',', GoalText),
    format("~w~t~14|~w~t~28|~D~t~40|~0f~t~52|~2f~t~64|~2f~t~76|~2f~t~88|pair ~w (~w -> ~w), step ~w~n",
           [Noise, Model, N, PerS, Mean * 1000, P95 * 1000, Max * 1000,
            I, CountsText, GoalText, Step]).

%   pair_times(+Scale, +Noise, +Pair, -Timed, ?Tail): the CPU time of
%   each decision of the robot's run on Pair, `T-at(I, Step)`.
pair_times(Scale, Noise, pair(I, Counts, Goal), [Timed|T], T) :-
    (   Noise =:= 0 -> Model = interval ; Model = probability ),
    online_agent(Scale, Model, Noise, 0.05, 0.99, Goal, Agent0),
    sim_env_initial(Scale, Counts, Noise, I, Env0),
    run_timed(I, 1, Agent0, Env0, Timed).

%   The online loop (at most 100 actions), timing each decision.
run_timed(_, 101, _, _, []) :-
    !.
run_timed(I, Step, Agent0, Env0, [T-at(I, Step)|Ts]) :-
    statistics(cputime, T0),
    agent_decision(Agent0, Decision),
    statistics(cputime, T1),
    T is T1 - T0,
    (   Decision = stop(_)
    ->  Ts = []
    ;   (   Decision = do(Action, Agent1)
        ->  true
        ;   Decision = do(Action),
            Agent1 = Agent0
        ),
        sim_env_step(Action, Env0, Outcome, Env1),
        agent_after(Action, Outcome, Agent1, Agent2),
        Step1 is Step + 1,
        run_timed(I, Step1, Agent2, Env1, Ts)
    ).

sample_run(N, Noise) :-
    experiment_setting([planner(online), seed(1), jobs(2)], S),
    online_experiment(S, [sample(N), noise(Noise)], R),
    online_report(text, R, current_output),
    nl.
