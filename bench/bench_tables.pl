/*  Benchmark: the search planner (the engine's search over the paper's
    domain) on the paper's Tables 3-5; median of several runs.

    swipl -p library=prolog bench/bench_tables.pl
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/world)).
:- use_module(library(qgolog/blocks/tables)).
:- use_module(library(qgolog/blocks/search_planner)).

:- initialization(main, main).

runs(7).

main :-
    paper_scale(Scale),
    format("search planner on the paper's runs (median of ~w runs, CPU time)~n~n", [7]),
    format("| run | moves | nodes | median ms |~n|---|---|---|---|~n"),
    forall(member(T, [table3, table4, table5]), bench_table(Scale, T)).

bench_table(Scale, T) :-
    paper_scenario(T, S),
    observe_counts(Scale, S.initial, Observed),
    runs(N),
    numlist(1, N, Is),
    maplist(time_plan(Scale, Observed, S.goal), Is, Times, [Moves-Nodes|_]),
    msort(Times, Sorted),
    Mid is (N + 1) // 2,
    nth1(Mid, Sorted, Median),
    Ms is Median * 1000,
    format("| ~w | ~w | ~w | ~1f |~n", [T, Moves, Nodes, Ms]).

time_plan(Scale, Observed, Goal, _, T, Moves-Nodes) :-
    statistics(cputime, T0),
    search_plan(Scale, Observed, Goal, [], Plan, _, Stats),
    statistics(cputime, T1),
    T is T1 - T0,
    length(Plan, Moves),
    Nodes = Stats.nodes.
