/*  QGolog test runner.

    swipl test/run_tests.pl [--full] [NAME ...]

    Loads every test/test_*.pl (or, given names, test/test_NAME.pl for
    each; a name with a / is a file, without .pl), runs their plunit units one by one and ends with the ten
    slowest units and then the line "N passed, N failed" (plain integers;
    a test counts once, however many of its assertions fail).  Exits 0
    only when nothing failed.

    --full also runs the exhaustive tier: the tests ask test_tier:tier/1
    (test/tier.pl) and draw all their cases, not the quick sample.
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
:- use_module(library(pairs)).
:- use_module(library(aggregate)).

%   The runner's own bookkeeping of one run of the tests (this is a
%   script, not a library: the facts live for one process).
:- dynamic
    phase/1,                    % loading or setup(Unit) or running
    load_problem/1,             % Message
    test_ran/1,                 % Unit:Test:Line
    test_failed/1,              % Unit:Test:Line
    unit_problem/1,             % Unit
    unit_time/3.                % Unit, Wall, Cpu

:- multifile user:message_hook/3.

%   A test ends: plunit prints plunit(end(Unit:Test, File:Line, STO)) at
%   level silent for every test it runs (each binding of forall/1 is a
%   test of its own).
user:message_hook(plunit(end(Unit:Test, _File:Line, _)), silent, _) :-
    assertz(test_ran(Unit:Test:Line)),
    fail.
%   A test fails: by an exception or a wrong answer, by assertions (one
%   message per failed assertion), or by sto.
user:message_hook(plunit(Failure), error, _) :-
    failure_key(Failure, Key),
    (   test_failed(Key)
    ->  true
    ;   assertz(test_failed(Key))
    ),
    fail.
%   An error while a unit's setup runs: plunit skips the unit silently.
user:message_hook(_, error, _) :-
    phase(setup(Unit)),
    (   unit_problem(Unit)
    ->  true
    ;   assertz(unit_problem(Unit))
    ),
    fail.
user:message_hook(plunit(begin(_Unit)), informational, _) :-
    retractall(phase(_)),
    assertz(phase(running)),
    fail.
%   An error or warning while the test files load (a syntax error, a test
%   plunit refuses) would otherwise just drop tests: it fails the run.
user:message_hook(Term, Kind, _) :-
    phase(loading),
    memberchk(Kind, [error, warning]),
    assertz(load_problem(Term)),
    fail.
%   The per-run totals plunit prints after each unit: the runner prints
%   its own, once, at the end.
user:message_hook(plunit(Total), informational, _) :-
    run_total(Total).

failure_key(failed(Unit, Test, Line, _), Unit:Test:Line).
failure_key(failed_assertion(Unit, Test, Line, _, _, _, _), Unit:Test:Line).
failure_key(sto(Unit, Test, Line), Unit:Test:Line).

run_total(all_passed(_)).
run_total(passed(_)).
run_total(no_tests).
run_total(failed(N)) :- integer(N).
run_total(failed_assertions(_)).
run_total(sto(N)) :- integer(N).
run_total(fixme(0, 0, 0)).

main(Argv) :-
    (   select('--full', Argv, Names)
    ->  Tier = full
    ;   Names = Argv,
        Tier = quick
    ),
    create_prolog_flag(qgolog_test_tier, Tier, [type(atom)]),
    test_files(Names, Files),
    get_time(L0),
    setup_call_cleanup(assertz(phase(loading)),
                       maplist(load_test_file, Files),
                       retractall(phase(_))),
    get_time(L1),
    LoadWall is L1 - L0,
    findall(Unit, current_test_unit(Unit, _), Units),
    maplist(run_unit, Units),
    report(Tier, LoadWall).

%   run_unit(+Unit): run it, timed (wall, and CPU of all threads, which
%   includes servers the unit starts).
run_unit(Unit) :-
    retractall(phase(_)),
    assertz(phase(setup(Unit))),
    get_time(W0),
    statistics(process_cputime, C0),
    (   catch(run_tests(Unit), E, (print_message(error, E), fail))
    ->  Ok = true
    ;   Ok = false
    ),
    statistics(process_cputime, C1),
    get_time(W1),
    retractall(phase(_)),
    Wall is W1 - W0,
    Cpu is C1 - C0,
    assertz(unit_time(Unit, Wall, Cpu)),
    (   Ok == false,
        \+ test_failed(Unit:_:_),
        \+ unit_problem(Unit)
    ->  assertz(unit_problem(Unit))
    ;   true
    ).

report(Tier, LoadWall) :-
    aggregate_all(count, load_problem(_), LoadProblems),
    aggregate_all(count, test_ran(_), Ran),
    aggregate_all(count, test_failed(_), FailedTests),
    aggregate_all(count, unit_problem(_), UnitProblems),
    Passed is Ran - FailedTests,
    Failed is FailedTests + UnitProblems + LoadProblems,
    (   LoadProblems > 0
    ->  format(user_error, "~d problem(s) while loading the tests~n",
               [LoadProblems])
    ;   true
    ),
    forall(unit_problem(Unit),
           format(user_error, "unit ~w did not run (its setup failed or it raised an error)~n",
                  [Unit])),
    forall(test_failed(Unit:Test:Line),
           ( unit_file_name(Unit, File),
             format(user_error, "FAILED ~w:~w ~q (~w)~n", [File, Line, Test, Unit]) )),
    slowest_units(10, Slowest),
    aggregate_all(sum(W), unit_time(_, W, _), UnitsWall),
    format("~nTier ~w; loading the test files ~2f s, the units ~2f s (wall).~n",
           [Tier, LoadWall, UnitsWall]),
    format("The ten slowest test units (wall s, CPU s of all threads):~n", []),
    forall(member(Wall-(Unit-Cpu), Slowest),
           ( unit_file_name(Unit, File),
             format("  ~t~2f~8| ~t~2f~16|  ~w (~w)~n", [Wall, Cpu, Unit, File]) )),
    format("~d passed, ~d failed~n", [Passed, Failed]),
    (   Failed =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

slowest_units(N, Slowest) :-
    findall(Wall-(Unit-Cpu), unit_time(Unit, Wall, Cpu), Pairs),
    keysort(Pairs, Ascending),
    reverse(Ascending, Descending),
    length(Descending, Len),
    K is min(N, Len),
    length(Slowest, K),
    append(Slowest, _, Descending).

unit_file_name(Unit, Name) :-
    (   current_unit_file(Unit, File)
    ->  absolute_file_name(qgolog(.), Top),
        (   atom_concat(Top, Rel0, File),
            atom_concat(/, Rel, Rel0)
        ->  Name = Rel
        ;   Name = File
        )
    ;   Name = '?'
    ).

current_unit_file(Unit, File) :-
    catch(plunit:unit_file(Unit, File), _, fail),
    !.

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

%   A name is test/test_NAME.pl; a name with a / is a file name, .pl
%   left out (swipl itself would load a .pl argument).
named_test_file(Dir, Name, File) :-
    (   sub_atom(Name, _, _, _, /)
    ->  absolute_file_name(Name, File, [extensions([pl]), access(read)])
    ;   format(atom(Base), 'test_~w.pl', [Name]),
        directory_file_path(Dir, Base, File)
    ).

test_file_name(E) :-
    sub_atom(E, 0, _, _, test_),
    file_name_extension(_, pl, E).

load_test_file(File) :-
    load_files(File, [if(not_loaded)]).
