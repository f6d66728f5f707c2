/*  Record the expected files of test/indigolog/vectors.pl from real IndiGolog runs.

    swipl test/indigolog/support/record_vectors.pl INDIGOLOG_DIR [Id ...]

    Runs every vector (or the given ones) under the interpreters it names,
    with indigolog_runner.pl, and writes test/indigolog/Id.Mode.expected.
    Where vectors.pl has a documented/5 fact (IndiGolog is broken on the
    run), the expected file holds the documented actions and status, and
    what IndiGolog printed goes in its header.
*/
:- initialization(main, main).

:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(vectors_io).

main([Dir|Ids]) :-
    indigolog_commit(Dir, Commit),
    forall(( vector_run(Id, Mode, File, Proc, Sensing, Exog),
             ( Ids == [] -> true ; memberchk(Id, Ids) ) ),
           record(Dir, Commit, Id, Mode, File, Proc, Sensing, Exog)).

indigolog_commit(Dir, Commit) :-
    catch(( process_create(path(git), ['-C', Dir, 'log', '-1', '--format=%h %cs'],
                           [stdout(pipe(Out))]),
            read_string(Out, _, S0), close(Out),
            split_string(S0, "", "\n ", [Commit]) ),
          _, Commit = "unknown commit").

%!  run_indigolog(+Dir, +Mode, +File, +Proc, +Sensing, +Exog, -Lines, -Status) is det.
run_indigolog(Dir, Mode, File, Proc, Sensing, Exog, Lines, Status) :-
    module_property(vectors_io, file(IoFile)),
    file_directory_name(IoFile, Support),
    directory_file_path(Support, 'indigolog_runner.pl', Runner),
    format(atom(ProcText), '~q', [Proc]),
    opt_args(sensing, Sensing, A1),
    opt_args(exog, Exog, A2),
    append([[Runner, Dir, Mode, File, ProcText], A1, A2, ['--timeout', '20']], Args),
    process_create(path(swipl), Args,
                   [stdout(pipe(Out)), stderr(null), process(Pid)]),
    read_string(Out, _, S),
    close(Out),
    process_wait(Pid, exit(Code)),
    output_lines(S, Lines),
    code_status(Code, Status).

opt_args(_, none, []) :- !.
opt_args(Key, F, [Opt, F]) :- format(atom(Opt), '--~w', [Key]).

code_status(0, ended) :- !.
code_status(1, no_execution) :- !.
code_status(4, timeout) :- !.
code_status(_, error).

record(Dir, Commit, Id, Mode, File, Proc, Sensing, Exog) :-
    indigolog_domain(Id, File, IFile),
    run_indigolog(Dir, Mode, IFile, Proc, Sensing, Exog, Lines, Status),
    expected_file(Id, Mode, Path),
    file_base_name(File, Base),
    interpreter_files(Mode, Files),
    setup_call_cleanup(
        open(Path, write, S),
        ( format(S, "% vector ~w (test/indigolog/vectors.pl): ~w, --proc ~q, ~w interpreter~n",
                 [Id, Base, Proc, Mode]),
          (   documented_run(Id, Mode, DocLines, DocStatus, Why)
          ->  atomic_list_concat(Lines, ' ', Printed),
              format(S, "% source: IndiGolog's documentation, see KNOWN_DIFFERENCES.md (~s)~n", [Why]),
              format(S, "% IndiGolog ~s (~w) prints instead: [~w] and ends: ~w~n",
                     [Commit, Files, Printed, Status]),
              format(S, "% status: ~w~n", [DocStatus]),
              forall(member(L, DocLines), format(S, "~w~n", [L]))
          ;   format(S, "% source: IndiGolog ~s (~w), SWI-Prolog 9.0.4~n", [Commit, Files]),
              format(S, "% status: ~w~n", [Status]),
              forall(member(L, Lines), format(S, "~s~n", [L]))
          )
        ),
        close(S)),
    length(Lines, N),
    format("~w ~w: ~d actions, ~w~n", [Id, Mode, N, Status]).

interpreter_files(main, 'interpreters/indigolog.pl + eval/eval_bat.pl').
interpreter_files(vanilla, 'interpreters/indigolog_plain.pl').
