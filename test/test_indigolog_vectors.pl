:- module(test_indigolog_vectors, []).

/*  IndiGolog's reference runs: every test/indigolog/ID.MODE.expected file
    is one test, running its vector (test/indigolog/vectors.pl) through
    `qgolog run FILE --proc P [--vanilla] [--sensing F] [--exog F]` in this
    process and comparing the standard output, line by line, with the
    expected actions, and the exit status with the expected end (0 ended,
    1 no execution).  The expected files come from real runs of IndiGolog
    a3e443e (main, 2025-05-20) under SWI-Prolog 9.0.4, or, where IndiGolog
    is broken (test/indigolog/KNOWN_DIFFERENCES.md), from what its
    documentation means; each file's header says which.

    A vector the present engine does not yet run is blocked here with the
    construct it needs: the lead unblocks them as the new engine lands.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(cli_capture).
:- use_module(indigolog/support/vectors_io).

%!  expected_case(-Id, -Mode) is nondet.
%   Every expected file in test/indigolog, by its vector and interpreter.
expected_case(Id, Mode) :-
    vector_dir(Dir),
    directory_files(Dir, Files0),
    msort(Files0, Files),
    member(F, Files),
    atom_concat(Stem, '.expected', F),
    atomic_list_concat(Parts, '.', Stem),
    append(IdParts, [ModeA], Parts),
    atomic_list_concat(IdParts, '.', Id),
    Mode = ModeA.

%!  run_argv(+Id, +Mode, -Argv) is semidet.
run_argv(Id, Mode, Argv) :-
    vector_run(Id, Mode, File, Proc, Sensing, Exog),
    !,
    format(atom(ProcText), '~q', [Proc]),
    (   Mode == vanilla -> V = ['--vanilla'] ; V = [] ),
    (   Sensing == none -> S = [] ; S = ['--sensing', Sensing] ),
    (   Exog == none -> X = [] ; X = ['--exog', Exog] ),
    append([[run, File, '--proc', ProcText], V, S, X], Argv).

status_code(ended, 0).
status_code(no_execution, 1).

check_vector(Id, Mode) :-
    expected_file(Id, Mode, Path),
    read_expected(Path, Expected, Status),
    assertion(status_code(Status, _)),
    assertion(run_argv(Id, Mode, _)),
    run_argv(Id, Mode, Argv),
    cli_run(Argv, Code, Out, _Err),
    output_lines(Out, Lines),
    assertion(Lines == Expected),
    status_code(Status, Want),
    assertion(Code == Want).

%   What each vector needs that the present engine lacks (measured on
%   main 18598e4: wrong output, exit 2 for an unknown option, or an error).
:- discontiguous blocked_vector/3.
:- include(indigolog/support/blocked).

test_options(Id, Mode, [blocked(Reason)]) :-
    blocked_vector(Id, Mode, Construct),
    !,
    format(atom(Reason), 'engine: ~w', [Construct]).
test_options(_, _, []).

vector_test_clauses(Clauses) :-
    findall(( test(Name, Opts) :- test_indigolog_vectors:check_vector(Id, Mode) ),
            ( expected_case(Id, Mode),
              format(atom(Name), '~w.~w', [Id, Mode]),
              test_options(Id, Mode, Opts) ),
            Clauses).

:- multifile user:term_expansion/2.
:- dynamic user:term_expansion/2.
user:term_expansion(indigolog_vector_tests, Clauses) :-
    test_indigolog_vectors:vector_test_clauses(Clauses).

:- begin_tests(indigolog_vectors).

%   every expected file belongs to a vector and every vector has its files
test(every_expected_file_has_a_vector) :-
    forall(test_indigolog_vectors:expected_case(Id, Mode),
           assertion(test_indigolog_vectors:run_argv(Id, Mode, _))).
test(every_vector_has_its_expected_file) :-
    forall(vector_run(Id, Mode, _, _, _, _),
           ( expected_file(Id, Mode, Path),
             assertion(exists_file(Path)) )).

indigolog_vector_tests.

:- end_tests(indigolog_vectors).
