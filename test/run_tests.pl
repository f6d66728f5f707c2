/*  QGolog test runner.

    swipl test/run_tests.pl [--full] [NAME ...]

    Loads every test/test_*.pl (or, given names, test/test_NAME.pl for
    each; a name with a / is a file, without .pl), runs their plunit units one by one and ends with the ten
    slowest units and then the line "N passed, N failed" (plain integers;
    a test counts once, however many of its assertions fail).  Exits 0
    only when nothing failed.

    --full also runs the exhaustive tier: the tests ask test_tier:tier/1
    (test/tier.pl) and draw all their cases, not the quick sample.

    --jobs N runs the files in N child processes at once (default: 2 when
    the machine has 2 or more cores, else 1); each child's output is
    printed whole when it ends, then the report of all of them.  The
    files are dealt to the children by size, largest first, each to the
    child with the least so far.  A test may therefore share the machine
    with another test file; no test depends on the speed or load of the
    machine.  --jobs 1 runs everything in this process.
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
:- use_module(library(process)).
:- use_module(library(readutil)).

%   The runner's own bookkeeping of one run of the tests (this is a
%   script, not a library: the facts live for one process).
:- dynamic
    phase/1,                    % loading or setup(Unit) or running
    load_problem/1,             % Message
    test_ran/1,                 % Unit:Test:Line
    test_failed/1,              % Unit:Test:Line
    unit_problem/1,             % Unit
    unit_time/3,                % Unit, Wall, Cpu
    unit_file/2.                % Unit, File (relative to the top)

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

main(Argv0) :-
    (   select('--full', Argv0, Argv1)
    ->  Tier = full
    ;   Argv1 = Argv0,
        Tier = quick
    ),
    (   append(Before, ['--child', Result|After], Argv1)
    ->  append(Before, After, Names),
        Mode = child(Result)
    ;   append(Before, ['--jobs', JobsA|After], Argv1)
    ->  append(Before, After, Names),
        atom_number(JobsA, Jobs),
        must_be(positive_integer, Jobs),
        Mode = jobs(Jobs)
    ;   Names = Argv1,
        current_prolog_flag(cpu_count, Cores),
        Jobs is max(1, min(2, Cores)),
        Mode = jobs(Jobs)
    ),
    test_files(Names, Files),
    (   Mode = jobs(J), J > 1, Files = [_, _|_]
    ->  run_children(J, Tier, Files)
    ;   run_here(Tier, Files, Mode)
    ).

%   run_here(+Tier, +Files, +Mode): load and run Files in this process;
%   report (Mode jobs(_)) or write the results for the parent
%   (child(ResultFile)).
run_here(Tier, Files, Mode) :-
    create_prolog_flag(qgolog_test_tier, Tier, [type(atom)]),
    get_time(L0),
    setup_call_cleanup(assertz(phase(loading)),
                       maplist(load_test_file, Files),
                       retractall(phase(_))),
    get_time(L1),
    LoadWall is L1 - L0,
    findall(Unit, current_test_unit(Unit, _), Units),
    maplist(run_unit, Units),
    (   Mode = child(Result)
    ->  write_results(Result, LoadWall),
        halt(0)
    ;   report(Tier, LoadWall)
    ).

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
    findall(U-F, ( unit_time(U, _, _), unit_file_name(U, F) ), UFs),
    forall(member(U-F, UFs), assertz(unit_file(U, F))),
    aggregate_all(count, load_problem(_), LoadProblems),
    report(Tier, LoadWall, LoadProblems, '').

%   report(+Tier, +LoadWall, +LoadProblems, +How): the failures, the ten
%   slowest units and the closing line, from the facts of this process
%   (or those read from the children); then halt with the status.
report(Tier, LoadWall, LoadProblems, How) :-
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
           ( unit_file(Unit, File),
             format(user_error, "FAILED ~w:~w ~q (~w)~n", [File, Line, Test, Unit]) )),
    slowest_units(10, Slowest),
    aggregate_all(sum(W), unit_time(_, W, _), UnitsWall),
    format("~nTier ~w~w; loading the test files ~2f s, the units ~2f s (wall).~n",
           [Tier, How, LoadWall, UnitsWall]),
    format("The ten slowest test units (wall s, CPU s of all threads):~n", []),
    forall(member(Wall-(Unit-Cpu), Slowest),
           ( unit_file(Unit, File),
             format("  ~t~2f~8| ~t~2f~16|  ~w (~w)~n", [Wall, Cpu, Unit, File]) )),
    format("~d passed, ~d failed~n", [Passed, Failed]),
    (   Failed =:= 0
    ->  halt(0)
    ;   halt(1)
    ).

                 /*******************************
                 *    FILES IN CHILD PROCESSES  *
                 *******************************/

%   run_children(+Jobs, +Tier, +Files): deal Files to Jobs children, run
%   them at once, print each one's output whole, then the report of all.
run_children(Jobs, Tier, Files) :-
    dealt_files(Jobs, Files, Groups),
    get_time(T0),
    maplist(start_child(Tier), Groups, Children),
    maplist(wait_child, Children),
    get_time(T1),
    maplist(print_child_log, Children),
    maplist(read_child_results, Children, LoadWalls, LoadProblemsList),
    max_list(LoadWalls, LoadWall),
    sum_list(LoadProblemsList, LoadProblems),
    length(Children, N),
    Elapsed is T1 - T0,
    format(string(How), ", ~d processes at once, ~2f s in all", [N, Elapsed]),
    report(Tier, LoadWall, LoadProblems, How).

%   Largest file first, each to the group with the fewest bytes so far.
dealt_files(Jobs, Files, Groups) :-
    map_list_to_pairs(file_bytes, Files, Sized0),
    keysort(Sized0, Ascending),
    reverse(Ascending, Sized),
    length(Groups0, Jobs),
    maplist(=(0-[]), Groups0),
    foldl(deal_file, Sized, Groups0, Groups1),
    pairs_values(Groups1, Reversed),
    maplist(reverse, Reversed, Groups2),
    exclude(==([]), Groups2, Groups).

file_bytes(File, Bytes) :-
    size_file(File, Bytes).

deal_file(Bytes-File, Groups0, Groups) :-
    keysort(Groups0, [Least-Fs|Rest]),
    Least1 is Least + Bytes,
    Groups = [Least1-[File|Fs]|Rest].

start_child(Tier, Files, child(Pid, Log, Result)) :-
    tmp_file(qgolog_test_log, Log),
    tmp_file(qgolog_test_result, Result),
    source_file(main(_), Runner),
    current_prolog_flag(executable, Swipl),
    (   Tier == full
    ->  TierArgs = ['--full']
    ;   TierArgs = []
    ),
    append([[Runner], TierArgs, ['--child', Result], Files], Args),
    open(Log, write, Out),
    process_create(Swipl, Args,
                   [ stdin(null), stdout(stream(Out)), stderr(stream(Out)),
                     process(Pid) ]),
    close(Out).

wait_child(child(Pid, _, _)) :-
    process_wait(Pid, _).

print_child_log(child(_, Log, _)) :-
    read_file_to_string(Log, Text, []),
    format("~s", [Text]),
    flush_output,
    delete_file(Log).

%   A child that ended without writing its results (it crashed) counts
%   as one load problem.
read_child_results(child(_, _, Result), LoadWall, LoadProblems) :-
    (   exists_file(Result),
        read_file_to_terms(Result, Terms, []),
        memberchk(load(LoadWall, LoadProblems), Terms)
    ->  forall(( member(T, Terms), T \= load(_, _) ), assertz(T))
    ;   format(user_error, "a test process ended without its results~n", []),
        LoadWall = 0,
        LoadProblems = 1
    ),
    (   exists_file(Result)
    ->  delete_file(Result)
    ;   true
    ).

%   The child's facts, for the parent: every test run and failed, the
%   units that did not run, each unit's times and file.
write_results(Result, LoadWall) :-
    aggregate_all(count, load_problem(_), LoadProblems),
    setup_call_cleanup(
        open(Result, write, Out),
        ( format(Out, "~q.~n", [load(LoadWall, LoadProblems)]),
          forall(test_ran(K), format(Out, "~q.~n", [test_ran(K)])),
          forall(test_failed(K), format(Out, "~q.~n", [test_failed(K)])),
          forall(unit_problem(U), format(Out, "~q.~n", [unit_problem(U)])),
          forall(unit_time(U, W, C),
                 ( unit_file_name(U, F),
                   format(Out, "~q.~n", [unit_time(U, W, C)]),
                   format(Out, "~q.~n", [unit_file(U, F)]) ))
        ),
        close(Out)).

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
