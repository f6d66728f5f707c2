/*  Benchmark of graded sensing and the simulated world under the exact
    belief models (interval, probability), beside the paper model.

    swipl -p library=prolog bench/bench_graded_exact.pl

    1. Sensing: a domain of N sensed quantities on a scale of Q
       qualities (as bench_graded_online.pl), loaded under each model
       (with_graded_model/2); CPU time of the load and of one sensing
       update (state_sensed/5: h(1) seen q1 after one put, border noise
       0.1).
    2. Online: `control` of domains/tank.pl under each model, 50 seeds
       (drawn truths); CPU per run and per step, and how many runs end
       with the truth inside the goal (level half 4..6, temp warm 3..4).

    A benchmark, not a test: it prints figures and checks nothing.
*/

:- initialization(main, main).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/qbelief/graded)).
:- use_module(library(qgolog/qbelief/graded_sim)).
:- use_module(sensed_domain).

models([paper, interval, probability]).

main :-
    models(Models),
    format("| model | quantities | qualities | load CPU s | one sensing update CPU ms |~n|---|---|---|---|---|~n"),
    forall(( member(M, Models), member(N-Q, [10-10, 100-10, 100-100]) ),
           load_row(M, N, Q)),
    nl,
    format("| model | runs | steps | CPU s per run | CPU ms per step | truth in the goal |~n|---|---|---|---|---|---|~n"),
    source_file(main, Me),
    file_directory_name(Me, Dir),
    directory_file_path(Dir, '../domains/tank.pl', Tank),
    forall(member(M, Models), online_row(M, Tank)).

load_row(M, N, Q) :-
    sensed_domain_clauses(N, Q, Clauses),
    statistics(cputime, T0),
    with_graded_model(M, domain_from_clauses(bench_graded_exact, Clauses, D)),
    statistics(cputime, T1),
    initial_state(D, S0),
    state_after(D, put(1), S0, S1),
    call_time(forall(between(1, 100, _),
                     state_sensed(D, look(1), q1, S1, _)), Time),
    domain_unload(D),
    Load is T1 - T0,
    Sense is Time.cpu * 1000 / 100,
    format("| ~w | ~w | ~w | ~3f | ~3f |~n", [M, N, Q, Load, Sense]).

online_row(M, File) :-
    Runs = 50,
    call_time(findall(Steps-In,
                      ( between(1, Runs, Seed),
                        graded_online(File, control, [seed(Seed), model(M)], R),
                        get_dict(steps, R, Steps),
                        get_dict(truth, R, Truth),
                        get_dict('level(tank)', Truth, L),
                        get_dict('temp(tank)', Truth, T),
                        ( between(4, 6, L), between(3, 4, T) -> In = 1 ; In = 0 ) ),
                      Pairs),
              Time),
    aggregate_all(sum(S), member(S-_, Pairs), Total),
    aggregate_all(sum(I), member(_-I, Pairs), Inside),
    PerRun is Time.cpu / Runs,
    PerStep is Time.cpu * 1000 / Total,
    format("| ~w | ~w | ~w | ~3f | ~3f | ~w of ~w |~n",
           [M, Runs, Total, PerRun, PerStep, Inside, Runs]).
