/*  test/indigolog_diff: QGolog next to a real IndiGolog, run by run.

    swipl test/indigolog/support/diff.pl INDIGOLOG_DIR [--qgolog-only]
          [--examples-2015 DIR] [Id ...]

    For every vector of test/indigolog/vectors.pl, under each interpreter it
    names: runs it under IndiGolog (indigolog_runner.pl) and under QGolog
    (bin/qgolog run FILE --proc P [--vanilla] [--sensing F] [--exog F]) and
    compares both with the expected file.  Then runs IndiGolog's own simple
    elevator examples (examples/elevator_simple/elevator_01.pl and
    elevator_02.pl, which run without a terminal once the runner answers
    for the environment) under both interpreters and under QGolog, and
    compares QGolog with IndiGolog.  With --examples-2015 DIR (the
    Examples/ folder of IndiGolog commit 70c2ada, Levesque's originals),
    also runs Examples/Elevator-Vanilla/example1-5.pl the same way, with
    the sensing outcomes and exogenous events written below.  Prints one line per difference and
    ends with `N runs, N differences`.  Exit 0 when there are none.
*/
:- initialization(main, main).

:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(vectors_io).

:- dynamic counted/1, examples_2015/1.

main([Dir0|Args]) :-
    absolute_file_name(Dir0, Dir),
    (   select('--qgolog-only', Args, Args1) -> QOnly = true ; Args1 = Args, QOnly = false ),
    (   append(Pre, ['--examples-2015', Ex0|Post], Args1)
    ->  absolute_file_name(Ex0, Ex), assertz(examples_2015(Ex)), append(Pre, Post, Ids)
    ;   Ids = Args1
    ),
    assertz(counted(runs(0))), assertz(counted(diffs(0))),
    forall(( vector_run(Id, Mode, File, Proc, Sensing, Exog),
             ( Ids == [] -> true ; memberchk(Id, Ids) ) ),
           compare_vector(QOnly, Dir, Id, Mode, File, Proc, Sensing, Exog)),
    (   Ids == []
    ->  forall(own_example(Dir, Name, File, Proc, Modes, Sensing, Exog),
               forall(member(Mode, Modes),
                      compare_own(Dir, Name, Mode, File, Proc, Sensing, Exog)))
    ;   true
    ),
    counted(runs(R)), counted(diffs(D)),
    format("~d runs, ~d differences~n", [R, D]),
    ( D =:= 0 -> halt(0) ; halt(1) ).

bump(Key) :-
    T =.. [Key, N0], retract(counted(T)), N is N0 + 1,
    T1 =.. [Key, N], assertz(counted(T1)).

compare_vector(QOnly, Dir, Id, Mode, File, Proc, Sensing, Exog) :-
    bump(runs),
    expected_file(Id, Mode, Path),
    read_expected(Path, Want, WantStatus),
    (   documented_run(Id, Mode, _, _, _) -> Doc = true ; Doc = false ),
    (   QOnly == false
    ->  indigolog_domain(Id, File, IFile),
        indigolog_run(Dir, Mode, IFile, Proc, Sensing, Exog, ILines, IStatus),
        (   Doc == false
        ->  report(Id, Mode, 'IndiGolog now', ILines-IStatus, 'expected', Want-WantStatus)
        ;   true
        )
    ;   true
    ),
    qgolog_run(Mode, File, Proc, Sensing, Exog, QLines, QStatus),
    report(Id, Mode, 'QGolog', QLines-QStatus, 'expected', Want-WantStatus).

compare_own(Dir, Name, Mode, File, Proc, Sensing, Exog) :-
    bump(runs),
    indigolog_run(Dir, Mode, File, Proc, Sensing, Exog, ILines, IStatus),
    qgolog_run(Mode, File, Proc, Sensing, Exog, QLines, QStatus),
    report(Name, Mode, 'QGolog', QLines-QStatus, 'IndiGolog', ILines-IStatus).

report(_, _, _, Lines-Status, _, Lines-Status) :- !.
report(Id, Mode, WhoA, LA-SA, WhoB, LB-SB) :-
    bump(diffs),
    length(LA, NA), length(LB, NB),
    first_difference(LA, LB, 1, At),
    format("DIFF ~w (~w): ~w ~d actions, ~w; ~w ~d actions, ~w; first difference at line ~w~n",
           [Id, Mode, WhoA, NA, SA, WhoB, NB, SB, At]),
    format("     ~w: ~w~n     ~w: ~w~n", [WhoA, LA, WhoB, LB]).

first_difference([X|A], [X|B], N, At) :- !, N1 is N + 1, first_difference(A, B, N1, At).
first_difference([], [], _, none) :- !.
first_difference(_, _, N, N).

support_file(Name, Path) :-
    module_property(vectors_io, file(IoFile)),
    file_directory_name(IoFile, Support),
    directory_file_path(Support, Name, Path).

indigolog_run(Dir, Mode, File, Proc, Sensing, Exog, Lines, Status) :-
    support_file('indigolog_runner.pl', Runner),
    format(atom(ProcText), '~q', [Proc]),
    opt_args(sensing, Sensing, A1),
    opt_args(exog, Exog, A2),
    append([[Runner, Dir, Mode, File, ProcText], A1, A2, ['--timeout', '60']], Args),
    run_process(path(swipl), Args, Lines, Status).

qgolog_run(Mode, File, Proc, Sensing, Exog, Lines, Status) :-
    vector_dir(VDir),
    directory_file_path(VDir, '../../bin/qgolog', Exe0),
    absolute_file_name(Exe0, Exe),
    format(atom(ProcText), '~q', [Proc]),
    ( Mode == vanilla -> V = ['--vanilla'] ; V = [] ),
    opt_args(sensing, Sensing, A1),
    opt_args(exog, Exog, A2),
    append([['60', Exe, run, File, '--proc', ProcText], V, A1, A2], Args),
    run_process(path(timeout), Args, Lines, Status).

opt_args(_, none, []) :- !.
opt_args(Key, F, [Opt, F]) :- format(atom(Opt), '--~w', [Key]).

run_process(Exe, Args, Lines, Status) :-
    process_create(Exe, Args, [stdout(pipe(Out)), stderr(null), process(Pid)]),
    read_string(Out, _, S),
    close(Out),
    process_wait(Pid, Exit),
    output_lines(S, Lines),
    exit_status(Exit, Status).

exit_status(exit(0), ended) :- !.
exit_status(exit(1), no_execution) :- !.
exit_status(exit(2), bad_input) :- !.
exit_status(exit(4), timeout) :- !.
exit_status(exit(124), timeout) :- !.
exit_status(E, error(E)).

%   IndiGolog's own examples that run without a terminal:
%   own_example(+Dir, -Name, -File, -Proc, -Modes, -Sensing, -Exog)
own_example(Dir, Name, File, control(C), [main, vanilla], none, none) :-
    directory_file_path(Dir, 'examples/elevator_simple/elevator_01.pl', File),
    exists_file(File),
    member(C, [basic, smart, dumb]),
    format(atom(Name), 'indigolog:elevator_01:~w', [C]).
own_example(Dir, 'indigolog:elevator_02:basic(1)', File, control(basic(1)), [vanilla],
            Sensing, none) :-
    directory_file_path(Dir, 'examples/elevator_simple/elevator_02.pl', File),
    exists_file(File),
    %  the outcomes of the run its README shows
    lines_file([off, on, off, on, off, off], Sensing).
own_example(_, Name, File, Proc, [main, vanilla], Sensing, Exog) :-
    examples_2015(Ex),
    example_2015(N, Proc, SensingLines, ExogLines),
    format(atom(Base), 'Elevator-Vanilla/example~d.pl', [N]),
    directory_file_path(Ex, Base, File),
    exists_file(File),
    format(atom(Name), '70c2ada:example~d:~w', [N, Proc]),
    lines_file(SensingLines, Sensing),
    lines_file(ExogLines, Exog).

%   example_2015(N, Proc, SensingOutcomes, ExogLines)
example_2015(1, control, [], []).
example_2015(2, smart_control, [], []).
example_2015(2, dumb_control, [], []).
example_2015(3, control, [], [after(0, on(2)), after(1, heat), after(2, heat),
                             after(4, smoke), after(6, reset), after(7, on(5))]).
example_2015(4, control, S, []) :-
    length(Off, 40), maplist(=(off), Off),
    append([off, on, off, off, on, off], Off, S).
example_2015(5, control, [[0,1,0,0,1,0], [0,0,0,0,0,0], [0,0,0,0,0,0],
                          [0,0,0,0,0,0], [0,0,0,0,0,0], [0,0,0,0,0,0]], []).

lines_file([], none) :- !.
lines_file(Terms, File) :-
    tmp_file(vector, File),
    setup_call_cleanup(open(File, write, S),
                       forall(member(T, Terms), format(S, "~q.~n", [T])),
                       close(S)).
