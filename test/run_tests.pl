/*  QGolog test runner.

    swipl test/run_tests.pl [NAME ...]

    Loads every test/test_*.pl (or, given names, test/test_NAME.pl for
    each), runs their plunit units and ends with the line
    "N passed, N failed".  Exits 0 only when nothing failed.
*/

:- initialization(main, main).

:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, '..', Top0),
   absolute_file_name(Top0, Top),
   directory_file_path(Top, prolog, Lib),
   asserta(user:file_search_path(library, Lib)),
   asserta(user:file_search_path(qgolog, Top)).

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).

:- dynamic totals/2.
:- dynamic loading/0.
:- dynamic load_problem/1.

%   plunit prints its overall summary as plunit(Dict) at level silent;
%   we catch it to print the one line CI reads.
:- multifile user:message_hook/3.
user:message_hook(plunit(Summary), _, _) :-
    is_dict(Summary),
    get_dict(passed, Summary, Passed),
    retractall(totals(_, _)),
    Failed is Summary.failed + Summary.failed_assertions + Summary.sto,
    assertz(totals(Passed, Failed)),
    fail.

%   An error or warning while the test files load (a syntax error, a
%   test plunit refuses) would otherwise just drop tests: it fails the run.
user:message_hook(Term, Kind, _) :-
    loading,
    memberchk(Kind, [error, warning]),
    assertz(load_problem(Term)),
    fail.

main(Argv) :-
    test_files(Argv, Files),
    setup_call_cleanup(assertz(loading),
                       maplist(load_test_file, Files),
                       retractall(loading)),
    aggregate_all(count, load_problem(_), LoadProblems),
    (   catch(run_tests, E, (print_message(error, E), fail))
    ->  Ok = true
    ;   Ok = false
    ),
    (   totals(Passed, Failed)
    ->  true
    ;   Passed = 0, Failed = 1
    ),
    (   Ok == false, Failed =:= 0
    ->  Failed2 = 1
    ;   Failed2 = Failed
    ),
    Failed1 is Failed2 + LoadProblems,
    (   LoadProblems > 0
    ->  format(user_error, "~D problem(s) while loading the tests~n",
               [LoadProblems])
    ;   true
    ),
    format("~D passed, ~D failed~n", [Passed, Failed1]),
    (   Failed1 =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

test_files([], Files) :-
    !,
    absolute_file_name(qgolog(test), Dir, [file_type(directory)]),
    directory_files(Dir, Entries),
    include(test_file_name, Entries, Names0),
    msort(Names0, Names),
    maplist(directory_file_path(Dir), Names, Files).
test_files(Names, Files) :-
    absolute_file_name(qgolog(test), Dir, [file_type(directory)]),
    maplist(named_test_file(Dir), Names, Files).

named_test_file(Dir, Name, File) :-
    format(atom(Base), 'test_~w.pl', [Name]),
    directory_file_path(Dir, Base, File).

test_file_name(E) :-
    sub_atom(E, 0, _, _, test_),
    file_name_extension(_, pl, E).

load_test_file(File) :-
    load_files(File, [if(not_loaded)]).
