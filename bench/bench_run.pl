/*  Benchmark of `qgolog run` on the paper's domain (not a test).

        swipl -p library=prolog bench/bench_run.pl

    domains/moving_blocks.pl with the initial situation of the paper's
    Tables 3, 4 and 5 (the file's own initially/2 clauses replaced), run
    as `qgolog run FILE` does (online, main semantics: its main procedure
    is shortest/2 with the file's lower bound), and with the plain
    breadth-first `main_bfs` for comparison.  Prints the seconds after
    loading (load time apart) and the plan.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(statistics)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/interpreter)).

:- initialization(main, main).

%   table(Name, Seen, Goal): qualities seen and goal qualities, columns 1-5.
table('Table 3', [medium, small, zero, large, medium], [small, small, medium, medium, small]).
table('Table 4', [large, medium, small, large, zero], [medium, medium, large, medium, small]).
table('Table 5', [medium, small, zero, medium, large], [large, zero, small, small, large]).

main :-
    source_file(main, Me),
    file_directory_name(Me, Dir),
    directory_file_path(Dir, '../domains/moving_blocks.pl', Src),
    read_file_to_string(Src, Text, []),
    sub_string(Text, Before, _, _, "/* The initial situation"),
    sub_string(Text, 0, Before, _, Head),
    once(sub_string(Text, Start, _, _, "/* The robot's task")),
    sub_string(Text, Start, _, 0, Tail),
    format("~w~t~12|~w~t~24|~w~t~36|~w~n", [table, proc, seconds, plan]),
    forall(table(Name, Seen, Goal),
           ( forall(table_proc(Name, Proc),
                    bench_table(Head, Tail, Name, Seen, Goal, Proc)) )).

%   main_bfs takes ~40 s on Tables 3 and 4: only Table 5 is timed.
table_proc(_, main).
table_proc('Table 5', main_bfs).

bench_table(Head, Tail, Name, Seen, Goal, Proc) :-
    initial_clauses(Seen, Goal, Init),
    tmp_file_stream(text, File, S),
    format(S, "~s~s~n~s", [Head, Init, Tail]),
    close(S),
    domain_load(File, D),
    statistics(cputime, T0),
    program_run(D, Proc, [max_nodes(5000000)], Run),
    statistics(cputime, T1),
    run_actions(Run, Actions),
    Run = run(_, Ending, _),
    T is T1 - T0,
    domain_unload(D),
    delete_file(File),
    length(Actions, N),
    format("~w~t~12|~w~t~24|~3f~t~36|~w moves (~w): ~w~n",
           [Name, Proc, T, N, Ending, Actions]).

initial_clauses(Seen, Goal, Text) :-
    numlist(1, 5, Cols),
    foldl(column_clauses, Cols, Seen, Goal, Parts, []),
    atomic_list_concat(Parts, Text).

column_clauses(C, Q, G) -->
    { format(atom(A), "initially(believe(~w), ~w).~ninitially(goal(~w), ~w).~n",
             [C, Q, C, G]) },
    [A],
    degree_clauses([zero, small, medium, large], C, Q).

degree_clauses([], _, _) --> [].
degree_clauses([K|Ks], C, Q) -->
    { (K == Q -> V = '1.0' ; V = '0.0'),
      format(atom(A), "initially(~w(~w), ~w).~n", [K, C, V]) },
    [A],
    degree_clauses(Ks, C, Q).
