/*  Benchmark of the success experiment on the paper's setting.

    swipl -p library=prolog bench/bench_experiment.pl [--sample N]
                                 [--jobs J] [--full]

    With the default planner and every goal the experiment plans and
    counts once per multiset of (observed, goal) column types (15,504 in
    the paper's setting, 5 columns, 0..12, width 4), weighted by the
    number of (observation, goal) pairs it stands for.  This times that
    work (optimal_plan/6 and the weighted counting of one multiset) on N
    of the multisets (default 500, evenly spread over their sorted list)
    on one thread, per method of the optimal planner, and projects the
    full setting's CPU time and its wall time on J jobs (default 2).
    With --full it also runs the full setting and prints its wall and
    CPU time (other processes on the machine lengthen the wall time, not
    the CPU time) and the figures.
*/

:- use_module(library(qgolog/experiments/success)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/report)).
:- use_module(library(qgolog/blocks/optimal)).
:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).

:- initialization(main, main).

opt_type(sample, sample, integer).
opt_type(full,   full,   boolean).
opt_type(jobs,   jobs,   integer).

main(Argv) :-
    argv_options(Argv, _, Options, []),
    option(sample(N), Options, 500),
    option(jobs(Jobs), Options, 2),
    experiment_setting([jobs(Jobs)], Setting),
    Scale = Setting.scale,
    Names = Setting.qualities,
    findall(O-G, ( member(O, Names), member(G, Names) ), Types0),
    msort(Types0, Types),
    findall(K, qgolog_experiment_success:type_multiset(5, Types, K), Keys),
    length(Keys, NK),
    spread(Keys, N, Sample),
    length(Sample, NS),
    format("Paper setting: 5 columns, 0..12, width 4; optimal planner; 1 thread.~n"),
    maplist(timed_key(Scale), Sample, Timed),
    pairs_keys_values(Timed, Methods, Times),
    sum_list(Times, Total),
    msort(Methods, Ms),
    clumped(Ms, Counts),
    forall(member(M-C, Counts),
           ( aggregate_all(sum(T), member(M-T, Timed), TM),
             aggregate_all(max(T), member(M-T, Timed), Max),
             format("  ~w~t~14|~D multisets~t~32|~2f s~t~42|mean ~1f ms~t~58|max ~1f ms~n",
                    [M, C, TM, 1000 * TM / C, 1000 * Max])
           )),
    PerKey is Total / max(NS, 1),
    CPU is NK * PerKey,
    format("  ~D of ~D multisets planned and counted: ~2f s, ~1f ms each~n",
           [NS, NK, Total, 1000 * PerKey]),
    format("  projected full setting: ~0f s of CPU, ~0f s (~1f min) wall on ~w free cores~n",
           [CPU, CPU / Jobs, CPU / Jobs / 60, Jobs]),
    (   option(full(true), Options)
    ->  statistics(cputime, C0),
        success_experiment(Setting, [progress(true)], Result),
        statistics(cputime, C1),
        CPUFull is C1 - C0,
        format("  actual full setting on ~w jobs: ~1f s wall, ~1f s CPU~n~n",
               [Jobs, Result.seconds, CPUFull]),
        success_report(text, Result, current_output)
    ;   true
    ).

%   The CPU time of one multiset's plan and weighted counts, and the
%   optimal planner's method for it.
timed_key(Scale, Key, Method-Time) :-
    pairs_keys_values(Key, O, G),
    optimal_plan(Scale, O, G, _, _, Method),
    length(Key, C),
    length(Zeros, C),
    maplist(=(0), Zeros),
    Acc0 = acc(0, counts(0, 0, Zeros, 0, 0), 0, 0, 0),
    statistics(cputime, T0),
    qgolog_experiment_success:key_acc(Scale, Key, Acc0, _),
    statistics(cputime, T1),
    Time is T1 - T0.

%   At most N elements of List, evenly spread.
spread(List, N, Sample) :-
    length(List, Len),
    Step is max(1, Len // max(N, 1)),
    findall(X, ( nth0(I, List, X), I mod Step =:= 0 ), Sample0),
    Take is min(N, Len),
    length(Sample, Take),
    append(Sample, _, Sample0).
