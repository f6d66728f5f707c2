/*  Benchmark of graded sensing and the simulated world of graded domains.

    swipl -p library=prolog bench/bench_graded_online.pl

    1. Loading: a domain of N sensed quantities on a scale of Q qualities
       (one graded/2, one graded_effect, one graded_senses per quantity
       family), loaded with domain_from_clauses/3; CPU time.
    2. Sensing: CPU time of one sensing update (state_sensed/5) on that
       domain.
    3. Online: `control` of domains/tank.pl and `careful` of
       domains/approach.pl, 50 seeds each (drawn truths); CPU per run and
       per step.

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

main :-
    format("| quantities | qualities | load CPU s | one sensing update CPU ms |~n|---|---|---|---|~n"),
    forall(member(N-Q, [10-10, 100-10, 100-100]), load_row(N, Q)),
    nl,
    format("| domain, procedure | runs | steps | CPU s per run | CPU ms per step |~n|---|---|---|---|---|~n"),
    source_file(main, Me),
    file_directory_name(Me, Dir),
    directory_file_path(Dir, '../domains/tank.pl', Tank),
    directory_file_path(Dir, '../domains/approach.pl', Approach),
    online_row(Tank, control),
    online_row(Approach, careful).

load_row(N, Q) :-
    sensed_domain_clauses(N, Q, Clauses),
    statistics(cputime, T0),
    domain_from_clauses(bench_graded, Clauses, D),
    statistics(cputime, T1),
    initial_state(D, S0),
    Last is Q - 1,
    format(atom(Seen), "q~w", [Last]),
    call_time(forall(between(1, 100, _),
                     state_sensed(D, look(1), Seen, S0, _)), Time),
    domain_unload(D),
    Load is T1 - T0,
    Sense is Time.cpu * 1000 / 100,
    format("| ~w | ~w | ~3f | ~3f |~n", [N, Q, Load, Sense]).

online_row(File, Proc) :-
    Runs = 50,
    call_time(findall(Steps,
                      ( between(1, Runs, Seed),
                        graded_online(File, Proc, [seed(Seed)], R),
                        get_dict(steps, R, Steps) ),
                      StepsList),
              Time),
    sum_list(StepsList, Total),
    PerRun is Time.cpu / Runs,
    PerStep is Time.cpu * 1000 / Total,
    file_base_name(File, Base),
    format("| ~w ~w | ~w | ~w | ~3f | ~3f |~n", [Base, Proc, Runs, Total, PerRun, PerStep]).
