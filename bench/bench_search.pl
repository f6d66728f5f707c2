/*  Benchmark of the engine's search (not a test).

        swipl -p library=prolog bench/bench_search.pl

    Breadth-first search of [star(pi(A, A)), ?(false)] on a W x H grid
    (four moves, start in a corner): the reachable configurations are
    exactly W*H, each expanded once, so the count of nodes is known and
    the figure is nodes expanded per second.  Then the same on the
    moving-blocks domain of the paper (domains/moving_blocks.pl), 5
    columns, 20 actions, ~18 causal laws per action, to depth 4.
*/

:- use_module(library(lists)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/search)).

:- initialization(main, main).

grid_clauses(W, H,
             [ prim_action(right), prim_action(left),
               prim_action(up), prim_action(down),
               prim_fluent(x), prim_fluent(y),
               poss(right, x < W), poss(left, x > 1),
               poss(up, y < H), poss(down, y > 1),
               causes_val(right, x, V1, V1 is x + 1),
               causes_val(left, x, V2, V2 is x - 1),
               causes_val(up, y, V3, V3 is y + 1),
               causes_val(down, y, V4, V4 is y - 1),
               initially(x, 1), initially(y, 1) ]).

main :-
    format("~w~t~30|~w~t~42|~w~t~54|~w~n", [case, nodes, seconds, 'nodes/s']),
    forall(member(W-H, [50-50, 100-100, 200-200]),
           bench_grid(W, H)),
    bench_blocks.

bench_grid(W, H) :-
    grid_clauses(W, H, Clauses),
    domain_from_clauses(grid, Clauses, D),
    P = [star(pi(A, A)), ?(false)],
    timed(search_program(D, P, [], R), T),
    R = no_execution(Stats),
    N = Stats.nodes,
    Expected is W * H,
    (   N =:= Expected
    ->  true
    ;   format("grid ~wx~w: expanded ~w, expected ~w~n", [W, H, N, Expected])
    ),
    report(grid(W, H), N, T),
    domain_unload(D).

bench_blocks :-
    (   absolute_file_name('domains/moving_blocks.pl', File,
                           [access(read), file_errors(fail)])
    ->  domain_load(File, D),
        P = [star(pi(X, pi(Y, move(X, Y)))), ?(false)],
        timed(search_program(D, P, [max_depth(4)], R), T),
        arg(1, R, Stats),
        report(moving_blocks(depth(4)), Stats.nodes, T),
        domain_unload(D)
    ;   true
    ).

timed(Goal, T) :-
    garbage_collect,
    statistics(cputime, T0),
    call(Goal),
    statistics(cputime, T1),
    T is T1 - T0.

report(Case, N, T) :-
    Rate is round(N / max(T, 1.0e-6)),
    format("~w~t~30|~D~t~42|~3f~t~54|~D~n", [Case, N, T, Rate]).
