/*  Benchmark: QGolog next to a real IndiGolog, same machine, same run.

    swipl -p library=prolog bench/bench_indigolog.pl INDIGOLOG_DIR
          [--cpu=S] [--requests=N]

    Times, each in a fresh process (wall-clock, start-up included, and the
    start-up of an empty run printed apart so that it can be subtracted):

    1. the lift's smart controller (test/indigolog/lift.pl, control(smart):
       search/1 over an iterative-deepening program, 24 actions);
    2. a ConGolog program with interrupts: test/indigolog/reactive.pl's
       control(robot), prioritized_interrupts/1 over an --exog script of N
       requests (default 150) with fires and heatwaves among them;
    3. the paper's moving blocks (domains/moving_blocks.pl) on Tables 3, 4
       and 5 under IndiGolog's own search/1: the file is rewritten into
       IndiGolog's dialect (causal_val/4 -> causes_val/4; pi over Prolog
       variables -> pi over atoms, which the main interpreter needs;
       QGolog's shortest/1,2 -> IndiGolog's search/1) with
       each table's initial situation, and QGolog runs the same rewritten
       file (and, for Table 3, domains/moving_blocks.pl itself).

    under IndiGolog's main and vanilla interpreters (through
    test/indigolog/support/indigolog_runner.pl) and under `bin/qgolog run`
    (--vanilla for the vanilla column).  Every run has a limit of S seconds
    of CPU time (default 60; `ulimit -t`, so that a loaded machine does not
    cut a run short) and of 20 S seconds of wall-clock time.  A benchmark: it prints figures and checks nothing.
    Not in run_bench.pl: it needs an IndiGolog checkout (see
    test/indigolog/README.md).
*/

:- use_module(library(main)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/world)).
:- use_module(library(qgolog/blocks/tables)).

:- initialization(main, main).

opt_type(cpu,      cpu,      integer).
opt_type(requests, requests, integer).

main(Argv) :-
    argv_options(Argv, Pos, Options, []),
    (   Pos = [Dir0]
    ->  absolute_file_name(Dir0, Dir), assertz(bench_dir(Dir))
    ;   format(user_error, "usage: bench_indigolog.pl INDIGOLOG_DIR [--cpu=S] [--requests=N]~n", []),
        halt(2)
    ),
    option(cpu(Limit), Options, 60),
    option(requests(N), Options, 150),
    top_dir(Top),
    describe(Dir),
    format("~nLimits: ~d s of CPU time, ~d s of wall-clock time per run.~n", [Limit, 20 * Limit]),
    format("wall s: the whole process, start-up included; in-run CPU s: IndiGolog's run after loading.~n"),
    format("~n| workload | system | status | actions | wall s | in-run CPU s |~n|---|---|---|---|---|---|~n"),
    directory_file_path(Top, 'test/indigolog/plain.pl', Plain),
    bench_all('start-up (empty program)', Plain, nothing, [], Limit),
    directory_file_path(Top, 'test/indigolog/lift.pl', Lift),
    bench_all('lift control(smart)', Lift, control(smart), [], Limit),
    directory_file_path(Top, 'test/indigolog/reactive.pl', Reactive),
    robot_exog(N, Exog),
    format(atom(RName), 'interrupts, ~d requests', [N]),
    bench_all(RName, Reactive, control(robot), ['--exog', Exog], Limit),
    forall(member(T, [table3, table4, table5]),
           ( blocks_file(Top, T, BFile),
             format(atom(BName), 'moving blocks ~w', [T]),
             bench_all(BName, BFile, main, [], Limit) )),
    directory_file_path(Top, 'domains/moving_blocks.pl', Paper),
    bench_qgolog('moving blocks table3, domains/moving_blocks.pl', main, Paper, main, [], Limit),
    forall(made_file(F), catch(delete_file(F), _, true)).

:- dynamic made_file/1.

top_dir(Top) :-
    source_file(top_dir(_), F),
    file_directory_name(F, B),
    file_directory_name(B, Top).

describe(Dir) :-
    current_prolog_flag(version, V),
    Major is V // 10000, Minor is (V // 100) mod 100, Patch is V mod 100,
    git_line(Dir, ICommit),
    top_dir(Top), git_line(Top, QCommit),
    format("SWI-Prolog ~w.~w.~w; IndiGolog ~s; QGolog ~s~n", [Major, Minor, Patch, ICommit, QCommit]),
    (   catch(read_file_to_string('/proc/cpuinfo', Info, []), _, fail),
        split_string(Info, "\n", "", Ls),
        member(L, Ls), sub_string(L, 0, _, _, "model name"),
        split_string(L, ":", " \t", [_, Model|_])
    ->  format("CPU: ~s~n", [Model])
    ;   true
    ).

git_line(Dir, Line) :-
    catch(( process_create(path(git), ['-C', Dir, log, '-1', '--format=%h %cs'],
                           [stdout(pipe(O)), stderr(null)]),
            read_string(O, _, S), close(O),
            split_string(S, "", "\n ", [Line]) ),
          _, Line = "?").

bench_all(Name, File, Proc, Extra, Limit) :-
    forall(member(Mode, [main, vanilla]),
           ( bench_indigolog(Name, Mode, File, Proc, Extra, Limit),
             bench_qgolog(Name, Mode, File, Proc, Extra, Limit) )).

bench_indigolog(Name, Mode, File, Proc, Extra, Limit) :-
    top_dir(Top),
    directory_file_path(Top, 'test/indigolog/support/indigolog_runner.pl', Runner),
    bench_args(Dir),
    format(atom(P), '~q', [Proc]),
    Wall is 20 * Limit,
    atom_number(L, Wall),
    append([[Runner, Dir, Mode, File, P], Extra, ['--timeout', L]], Args),
    absolute_file_name(path(swipl), Swipl, [access(execute)]),
    timed(Swipl, Args, Limit, Status, N, Err),
    (   sub_string(Err, B, _, _, "cpu("),
        sub_string(Err, B, _, 0, Tail),
        split_string(Tail, "()", "", [_, C|_])
    ->  number_string(Cpu, C)
    ;   Cpu = '-'
    ),
    format(atom(Sys), 'IndiGolog ~w', [Mode]),
    row(Name, Sys, Status, N, Cpu).

bench_qgolog(Name, Mode, File, Proc, Extra, Limit) :-
    top_dir(Top),
    directory_file_path(Top, 'bin/qgolog', Exe),
    format(atom(P), '~q', [Proc]),
    ( Mode == vanilla -> V = ['--vanilla'] ; V = [] ),
    append([[run, File, '--proc', P], V, Extra], Args),
    timed(Exe, Args, Limit, Status, N, _),
    format(atom(Sys), 'QGolog ~w', [Mode]),
    row(Name, Sys, Status, N, '-').

:- dynamic bench_dir/1.
bench_args(Dir) :- bench_dir(Dir).

row(Name, Sys, Status-Wall, N, Cpu) :-
    format("| ~w | ~w | ~w | ~w | ~2f | ~w |~n", [Name, Sys, Status, N, Wall, Cpu]).

%   timed(+Exe, +Args, +Limit, -Status-Wall, -Actions, -Err)
timed(Exe, Args, Limit, Status-Wall, N, Err) :-
    Kill is 20 * Limit + 5,
    atom_number(K, Kill),
    format(atom(Ulimit), 'ulimit -t ~d; exec "$0" "$@"', [Limit]),
    %  standard error goes to a file: IndiGolog logs a lot, and a pipe
    %  read after standard output would fill up and block it
    tmp_file_stream(text, ErrFile, ES),
    get_time(T0),
    process_create(path(timeout), [K, sh, '-c', Ulimit, Exe|Args],
                   [stdout(pipe(O)), stderr(stream(ES)), process(Pid)]),
    close(ES),
    read_string(O, _, Out),
    close(O),
    process_wait(Pid, Exit),
    get_time(T1),
    read_file_to_string(ErrFile, Err, []),
    delete_file(ErrFile),
    Wall is T1 - T0,
    split_string(Out, "\n", "", Ls0),
    exclude(==(""), Ls0, Ls),
    length(Ls, N),
    exit_status(Exit, Status).

exit_status(exit(0), ended) :- !.
exit_status(exit(1), no_execution) :- !.
exit_status(exit(2), bad_input) :- !.
exit_status(exit(4), timeout) :- !.
exit_status(exit(124), timeout) :- !.
exit_status(exit(137), cpu_limit) :- !.        % SIGKILL after SIGXCPU
exit_status(exit(152), cpu_limit) :- !.        % SIGXCPU
exit_status(killed(9), cpu_limit) :- !.
exit_status(killed(24), cpu_limit) :- !.
exit_status(E, E).

%   N requests to rooms 1-3, two actions apart, a fire every 25 and a
%   heatwave every 40
robot_exog(N, File) :-
    tmp_file(exog, File),
    assertz(made_file(File)),
    setup_call_cleanup(
        open(File, write, S),
        forall(between(1, N, I),
               ( R is (I mod 3) + 1, At is 2 * (I - 1),
                 format(S, "after(~d, request(~d)).~n", [At, R]),
                 ( I mod 25 =:= 0 -> format(S, "after(~d, fire).~n", [At]) ; true ),
                 ( I mod 40 =:= 0 -> format(S, "after(~d, heatwave).~n", [At]) ; true ) )),
        close(S)).

%   domains/moving_blocks.pl in IndiGolog's dialect, with table T's
%   initial situation
blocks_file(Top, T, File) :-
    directory_file_path(Top, 'domains/moving_blocks.pl', Src),
    read_file_to_terms(Src, Terms, []),
    paper_scale(Scale),
    paper_scenario(T, S),
    observe_counts(Scale, S.initial, Observed),
    findall(C, ( member(C0, Terms), dialect(C0, C) ), Kept),
    findall(initially(F, V), initial(Observed, S.goal, F, V), Init),
    format(atom(Base), 'moving_blocks_~w', [T]),
    tmp_file(Base, File0),
    atom_concat(File0, '.pl', File),
    assertz(made_file(File)),
    setup_call_cleanup(open(File, write, Out),
                       ( format(Out, "% domains/moving_blocks.pl for IndiGolog, ~w~n", [T]),
                         forall(member(C, Kept), portray_clause(Out, C)),
                         forall(member(C, Init), portray_clause(Out, C)) ),
                       close(Out)).

dialect((initially(_, _) :- _), _) :- !, fail.
dialect(initially(_, _), _) :- !, fail.
dialect(causal_val(A, F, V, C), causes_val(A, F, V, C)) :- !.
dialect(proc(N, B0), proc(N, B)) :- !,
    atom_pis(B0, 1, _),
    searched(B0, B).

%   QGolog's shortest/1,2 becomes IndiGolog's own search/1 (the paper ran
%   on IndiGolog's search; both systems then run the same program).
searched(T, T) :- var(T), !.
searched(shortest(E0, _Bound), search(E)) :- !, searched(E0, E).
searched(shortest(E0), search(E)) :- !, searched(E0, E).
searched(T0, T) :- compound(T0), !,
    T0 =.. [F|As0], maplist(searched, As0, As), T =.. [F|As].
searched(T, T).
dialect(C, C).

%   bind the Prolog variable of each pi to an atom: pi(x1, ...)
atom_pis(T, I, I) :- var(T), !.
atom_pis(pi(V, E), I0, I) :- var(V), !,
    format(atom(V), 'v~d', [I0]), I1 is I0 + 1, atom_pis(E, I1, I).
atom_pis(T, I0, I) :- compound(T), !,
    T =.. [_|As], foldl([A, J0, J]>>atom_pis(A, J0, J), As, I0, I).
atom_pis(_, I, I).

initial(Observed, Goals, F, V) :-
    nth1(N, Observed, Q),
    nth1(N, Goals, G),
    (   member(K, [large, medium, small, zero]),
        F =.. [K, N],
        ( K == Q -> V = 1.0 ; V = 0.0 )
    ;   F = believe(N), V = Q
    ;   F = goal(N), V = G
    ).
