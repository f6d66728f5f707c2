/*  Benchmark of the success experiment on the paper's setting.

    swipl -p library=prolog bench/bench_experiment.pl [--sample N] [--full]
                                                      [--planner optimal]

    Times a sample of observed vectors (default 2 of the 4^5 = 1024, each
    with all 1024 goals) on one thread: plans per second of the planner
    alone and of planning plus exact counting, and the projected time of
    the full setting (1,048,576 plans) on the given number of jobs.
    With --full it also runs the full setting (5 columns, 0..12, width 4)
    on 2 jobs and prints the actual time and the figures.
*/

:- use_module(library(experiments/success)).
:- use_module(library(experiments/setting)).
:- use_module(library(experiments/count)).
:- use_module(library(experiments/report)).
:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).

:- initialization(main, main).

opt_type(sample,  sample,  integer).
opt_type(full,    full,    boolean).
opt_type(planner, planner, atom).
opt_type(jobs,    jobs,    integer).

main(Argv) :-
    argv_options(Argv, _, Options, []),
    option(sample(N), Options, 2),
    option(planner(Planner), Options, optimal),
    option(jobs(Jobs), Options, 2),
    experiment_setting([planner(Planner), jobs(Jobs)], Setting),
    setting_planner(Setting, P),
    functor(P, Used, _),
    setting_observations(Setting, Os),
    setting_goals(Setting, Gs),
    length(Os, NO),
    length(Gs, NG),
    Step is max(1, NO // N),
    findall(O, (nth0(I, Os, O), I mod Step =:= 0), Sample0),
    length(Sample0, Len0),
    Take is min(N, Len0),
    length(Sample, Take),
    append(Sample, _, Sample0),
    length(Sample, NS),
    Plans is NS * NG,
    format("Paper setting: 5 columns, 0..12, width 4; ~w planner (~w); sample of ~w observed vectors x ~w goals = ~D plans, 1 thread.~n",
           [Planner, Used, NS, NG, Plans]),
    Scale = Setting.scale,
    statistics(cputime, C0),
    forall(( member(O, Sample), member(G, Gs) ),
           planner_plan(P, O, G, _, _)),
    statistics(cputime, C1),
    forall(( member(O, Sample), member(G, Gs) ),
           ( planner_plan(P, O, G, Plan, _),
             quality_box(Scale, O, Boxes),
             quality_box(Scale, G, GBoxes),
             plan_counts(Boxes, GBoxes, Plan, _)
           )),
    statistics(cputime, C2),
    TPlan is C1 - C0,
    TBoth is C2 - C1,
    PPS is Plans / max(TPlan, 1.0e-6),
    BPS is Plans / max(TBoth, 1.0e-6),
    Total is NO * NG,
    Projected is Total / BPS / Jobs,
    format("  planning only:        ~2f s, ~0f plans/s~n", [TPlan, PPS]),
    format("  planning + counting:  ~2f s, ~0f plans/s~n", [TBoth, BPS]),
    format("  projected full setting (~D plans) on ~w jobs: ~1f s (~1f min)~n",
           [Total, Jobs, Projected, Projected / 60]),
    (   option(full(true), Options)
    ->  success_experiment(Setting, [progress(true)], Result),
        format("  actual full setting on ~w jobs: ~1f s (~1f min)~n~n",
               [Jobs, Result.seconds, Result.seconds / 60]),
        success_report(text, Result, current_output)
    ;   true
    ).
