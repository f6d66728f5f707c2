/*  All benchmarks, one after the other (./dev bench).

    Benchmarks are not tests: they print figures and check nothing.
*/

:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).

:- initialization(main, main).

benchmark('bench_tables.pl',     "search planner on Tables 3-5").
benchmark('bench_search.pl',     "engine search, nodes per second").
benchmark('bench_run.pl',        "qgolog run on the paper's domain, Tables 3-5").
benchmark('bench_load.pl',       "domain loading, 291,720 lazy actions").
benchmark('bench_optimal.pl',    "optimal planner, 10 to 100,000 columns").
benchmark('bench_lexical.pl',    "lexical-first planner, 3 to 12 columns").
benchmark('bench_robust.pl',     "robust planner, 5 to 50 columns").
benchmark('bench_experiment.pl', "experiment: plans per second").
benchmark('bench_web_load.pl',   "web API under concurrent load").
benchmark('bench_online.pl',     "online robot: decisions per second, sampled experiment").
benchmark('bench_graded_online.pl', "graded sensing and the simulated world of graded domains").
benchmark('bench_graded.pl',     "graded declarations: 100 quantities x 100 qualities, Table 3").
benchmark('bench_graded_exact.pl', "graded sensing and the simulated world under the exact models").

main :-
    describe_machine,
    source_file(main, Me),
    file_directory_name(Me, Dir),
    directory_file_path(Dir, '../prolog', Lib),
    forall(benchmark(File, Title), run_benchmark(Dir, Lib, File, Title)).

describe_machine :-
    current_prolog_flag(version, V),
    Major is V // 10000, Minor is (V // 100) mod 100, Patch is V mod 100,
    (   catch(read_file_to_string('/proc/cpuinfo', Info, []), _, fail),
        split_string(Info, "\n", "", Lines),
        member(L, Lines),
        sub_string(L, 0, _, _, "model name"),
        split_string(L, ":", " \t", [_, Model|_])
    ->  true
    ;   Model = "unknown CPU"
    ),
    current_prolog_flag(cpu_count, Cores),
    format("# QGolog benchmarks~n~nMachine: ~w, ~w cores; SWI-Prolog ~w.~w.~w~n~n",
           [Model, Cores, Major, Minor, Patch]).

run_benchmark(Dir, Lib, File, Title) :-
    directory_file_path(Dir, File, Path),
    (   exists_file(Path)
    ->  format("## ~w (bench/~w)~n~n", [Title, File]),
        flush_output,
        atom_concat('library=', Lib, LibArg),
        process_create(path(swipl), ['-p', LibArg, Path],
                       [stdout(std), stderr(std), process(Pid)]),
        process_wait(Pid, Status),
        (   Status == exit(0)
        ->  true
        ;   format("(benchmark ended with ~w)~n", [Status])
        ),
        nl
    ;   true
    ).
