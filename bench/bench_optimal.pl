/*  Benchmark of the optimal planner.

    swipl -p library=prolog bench/bench_optimal.pl

    Times optimal_plan/6 on 10, 1,000, 10,000 and 100,000 columns of
    random observed qualities and goals on the paper's scale (median of
    several runs, CPU seconds) and prints a table.
*/

:- initialization(main, main).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/optimal)).

main :-
    paper_scale(Scale),
    scale_quality_names(Scale, Names),
    format("~w~t~12|~w~t~24|~w~t~36|~w~t~48|~w~n",
           [columns, 'median s', moves, reached, method]),
    forall(member(N-Runs, [10-9, 1000-7, 10000-5, 100000-3]),
           bench_row(Scale, Names, N, Runs)),
    format("~nEvery column seen large, goal small (one absorbing column):~n"),
    forall(member(N-Runs, [10000-5, 100000-3]),
           uniform_row(Scale, N, Runs)).

uniform_row(Scale, N, Runs) :-
    length(Observed, N),
    maplist(=(large), Observed),
    length(Goal, N),
    maplist(=(small), Goal),
    numlist(1, Runs, Is),
    maplist(timed_run(Scale, Observed, Goal), Is, Times, Results),
    report_row(N, Runs, Times, Results).

bench_row(Scale, Names, N, Runs) :-
    set_random(seed(N)),
    length(Observed, N),
    maplist(random_quality(Names), Observed),
    length(Goal, N),
    maplist(random_quality(Names), Goal),
    numlist(1, Runs, Is),
    maplist(timed_run(Scale, Observed, Goal), Is, Times, Results),
    report_row(N, Runs, Times, Results).

report_row(N, Runs, Times, Results) :-
    msort(Times, Sorted),
    Mid is Runs // 2,
    nth0(Mid, Sorted, Median),
    Results = [r(Moves, Reached, Method)|_],
    format("~D~t~12|~4f~t~24|~D~t~36|~w~t~48|~w~n",
           [N, Median, Moves, Reached, Method]).

random_quality(Names, Q) :-
    random_member(Q, Names).

timed_run(Scale, Observed, Goal, _, Time, r(Moves, Reached, Method)) :-
    garbage_collect,
    statistics(cputime, T0),
    optimal_plan(Scale, Observed, Goal, Plan, Reached, Method),
    statistics(cputime, T1),
    Time is T1 - T0,
    length(Plan, Moves).
