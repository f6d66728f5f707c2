/*  Benchmark of the robust planner.

    swipl -p library=prolog bench/bench_robust.pl

    For 5, 10, 20, 30 and 50 columns on the paper's scale it plans random
    scenarios (observed and goal qualities drawn uniformly, seeded, so
    every run plans the same cases) and prints a table of CPU times per
    plan, the share of cases where some plan has positive probability
    (otherwise the planner's second pass runs), and the mean p_success.
*/

:- initialization(main, main).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/robust)).

sizes([5, 10, 20, 30, 50]).

runs(N, Runs) :-
    (   N =< 10
    ->  Runs = 50
    ;   Runs = 10
    ).

main :-
    paper_scale(S),
    set_random(seed(2024)),
    format("~w~t~10|~w~t~18|~w~t~30|~w~t~42|~w~t~54|~w~n",
           [columns, runs, 'mean ms', 'max ms', 'p>0 share', 'mean p']),
    sizes(Sizes),
    forall(member(N, Sizes), bench_size(S, N)).

bench_size(S, N) :-
    runs(N, Runs),
    numlist(1, Runs, Is),
    maplist(bench_case(S, N), Is, Times, Ps),
    sum_list(Times, Total),
    max_list(Times, Max),
    Mean is Total / Runs,
    include(positive, Ps, Pos),
    length(Pos, NPos),
    Share is NPos / Runs,
    sum_list(Ps, SumP),
    MeanP is float(SumP) / Runs,
    format("~w~t~10|~w~t~18|~3f~t~30|~3f~t~42|~2f~t~54|~4f~n",
           [N, Runs, Mean, Max, Share, MeanP]).

positive(P) :-
    P > 0.

bench_case(S, N, _, Ms, P) :-
    scale_quality_names(S, Names),
    length(Obs, N),
    length(Goal, N),
    maplist(random_quality(Names), Obs),
    maplist(random_quality(Names), Goal),
    statistics(cputime, T0),
    robust_plan(S, Obs, Goal, [], R),
    statistics(cputime, T1),
    Ms is (T1 - T0) * 1000,
    P = R.p_success.

random_quality(Names, Q) :-
    random_member(Q, Names).
