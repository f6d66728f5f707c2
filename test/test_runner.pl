:- module(test_runner, []).

/*  The test runner itself (test/run_tests.pl), run as a child process on
    the fixtures in test/fixtures/: its closing line counts each test
    once, in plain integers, and is the last line; its exit status says
    whether anything failed; --full selects the full tier.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(tier).

top_dir(Top) :-
    module_property(test_runner, file(File)),
    file_directory_name(File, TestDir),
    file_directory_name(TestDir, Top).

%   runner(+Args, -Status, -Lines): run swipl test/run_tests.pl Args in
%   the top directory; Lines are its standard output lines.
runner(Args, Status, Lines) :-
    top_dir(Top),
    current_prolog_flag(executable, Swipl),
    setup_call_cleanup(
        process_create(Swipl, ['test/run_tests.pl'|Args],
                       [ cwd(Top), stdout(pipe(Out)), stderr(null),
                         process(Pid) ]),
        read_string(Out, _, Text),
        close(Out)),
    process_wait(Pid, exit(Status)),
    split_string(Text, "\n", "", Lines0),
    (   append(Lines, [""], Lines0)
    ->  true
    ;   Lines = Lines0
    ).

:- begin_tests(runner).

%   3 tests pass; 5 fail (one with two failed assertions, one with a
%   wrong answer, one by an error, two bindings of a forall); one unit's
%   setup fails.
test(each_failure_counts_once, Status-Last == 1-"3 passed, 6 failed") :-
    runner(['test/fixtures/runner_cases'], Status, Lines),
    last(Lines, Last).

test(slowest_units_before_the_closing_line) :-
    runner(['test/fixtures/runner_cases'], _, Lines),
    once(append(_, ["The ten slowest test units (wall s, CPU s of all threads):"|After],
                Lines)),
    length(After, 3),
    After = [Slowest|_],
    assertion(sub_string(Slowest, _, _, _, "(test/fixtures/runner_cases.pl)")).

test(quick_tier_by_default, Status-Last == 1-"0 passed, 1 failed") :-
    runner(['test/fixtures/runner_tier'], Status, Lines),
    last(Lines, Last).

test(full_tier, Status-Last == 0-"1 passed, 0 failed") :-
    runner(['--full', 'test/fixtures/runner_tier'], Status, Lines),
    last(Lines, Last).

%   Two files run in two child processes: the counts are the sum of both,
%   and the tier reaches the children.
test(two_processes_sum_the_counts, Status-Last == 1-"3 passed, 7 failed") :-
    runner(['--jobs', '2', 'test/fixtures/runner_cases', 'test/fixtures/runner_tier'],
           Status, Lines),
    last(Lines, Last).

test(two_processes_full_tier, Status-Last == 1-"4 passed, 6 failed") :-
    runner(['--full', '--jobs', '2', 'test/fixtures/runner_cases',
            'test/fixtures/runner_tier'],
           Status, Lines),
    last(Lines, Last).

test(one_process_same_counts, Status-Last == 1-"3 passed, 7 failed") :-
    runner(['--jobs', '1', 'test/fixtures/runner_cases', 'test/fixtures/runner_tier'],
           Status, Lines),
    last(Lines, Last).

test(tier_of_a_file_loaded_alone, T == quick) :-
    (   current_prolog_flag(qgolog_test_tier, full)
    ->  T = quick               % under --full there is nothing to check
    ;   tier(T)
    ).

:- end_tests(runner).
