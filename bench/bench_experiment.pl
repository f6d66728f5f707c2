/*  Benchmark of the success experiment on the paper's setting.

    swipl -p library=prolog bench/bench_experiment.pl [--sample N]
                                 [--pairs M] [--jobs J] [--full]

    The experiment plans once per multiset of (observed, goal) column
    types (15,504 in the paper's setting, 5 columns, 0..12, width 4) and
    then counts every (observation, goal) pair's true outcomes (1,048,576
    plans).  This times both on one thread: the optimal planner on N of
    the multisets (default 300, evenly spread over their sorted list) and
    the exact counting on M pairs (default 2,000, evenly spread), and
    projects the full setting on J jobs (default 2).  With --full it also
    runs the full setting and prints the actual time and the figures.
*/

:- use_module(library(qgolog/experiments/success)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/count)).
:- use_module(library(qgolog/experiments/report)).
:- use_module(library(qgolog/blocks/optimal)).
:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).

:- initialization(main, main).

opt_type(sample, sample, integer).
opt_type(pairs,  pairs,  integer).
opt_type(full,   full,   boolean).
opt_type(jobs,   jobs,   integer).

main(Argv) :-
    argv_options(Argv, _, Options, []),
    option(sample(N), Options, 300),
    option(pairs(M), Options, 2000),
    option(jobs(Jobs), Options, 2),
    experiment_setting([jobs(Jobs)], Setting),
    Scale = Setting.scale,
    setting_observations(Setting, Os),
    setting_goals(Setting, Gs),
    length(Os, NO),
    length(Gs, NG),
    Pairs is NO * NG,
    findall(K, ( member(O, Os), member(G, Gs), multiset_key(O, G, K) ), Ks0),
    sort(Ks0, Keys),
    length(Keys, NK),
    spread(Keys, N, KeySample),
    length(KeySample, NS),
    format("Paper setting: 5 columns, 0..12, width 4; optimal planner; 1 thread.~n"),
    statistics(cputime, C0),
    forall(member(K, KeySample), plan_multiset(Scale, K)),
    statistics(cputime, C1),
    TPlan is C1 - C0,
    PerPlan is TPlan / max(NS, 1),
    format("  planning ~D of ~D multisets: ~2f s, ~1f ms each, ~0f plans/s~n",
           [NS, NK, TPlan, 1000 * PerPlan, NS / max(TPlan, 1.0e-6)]),
    findall(O-G, ( member(O, Os), member(G, Gs) ), AllPairs),
    spread(AllPairs, M, PairSample),
    length(PairSample, NP),
    maplist(planned_pair(Scale), PairSample, Planned),
    statistics(cputime, C2),
    forall(member(p(O, G, Plan), Planned),
           ( quality_box(Scale, O, Boxes),
             quality_box(Scale, G, GBoxes),
             plan_counts(Boxes, GBoxes, Plan, _)
           )),
    statistics(cputime, C3),
    TCount is C3 - C2,
    PerCount is TCount / max(NP, 1),
    format("  counting ~D of ~D pairs: ~2f s, ~0f us each~n",
           [NP, Pairs, TCount, 1.0e6 * PerCount]),
    Projected is (NK * PerPlan + Pairs * PerCount) / Jobs,
    format("  projected full setting on ~w jobs: ~1f s (~1f min): planning ~1f s, counting ~1f s~n",
           [Jobs, Projected, Projected / 60, NK * PerPlan / Jobs,
            Pairs * PerCount / Jobs]),
    (   option(full(true), Options)
    ->  success_experiment(Setting, [progress(true)], Result),
        format("  actual full setting on ~w jobs: ~1f s (~1f min)~n~n",
               [Jobs, Result.seconds, Result.seconds / 60]),
        success_report(text, Result, current_output)
    ;   true
    ).

%   The sorted observed-goal column types of a pair.
multiset_key(O, G, Key) :-
    pairs_keys_values(Pairs, O, G),
    msort(Pairs, Key).

plan_multiset(Scale, Key) :-
    pairs_keys_values(Key, O, G),
    optimal_plan(Scale, O, G, _, _).

planned_pair(Scale, O-G, p(O, G, Plan)) :-
    optimal_plan(Scale, O, G, Plan, _).

%   At most N elements of List, evenly spread.
spread(List, N, Sample) :-
    length(List, Len),
    Step is max(1, Len // max(N, 1)),
    findall(X, ( nth0(I, List, X), I mod Step =:= 0 ), Sample0),
    Take is min(N, Len),
    length(Sample, Take),
    append(Sample, _, Sample0).
