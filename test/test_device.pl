:- module(test_device, []).

/*  The device line protocol (qgolog_golog_device) with the example device
    examples/device_sim.py and with misbehaving devices under
    test/devices/: one that exits at once, one that answers garbage, one
    that never answers, one that dies in the middle of a run.
*/

:- use_module(library(plunit)).
:- use_module(cli_capture).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/golog/device)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/online)).
:- use_module(library(qgolog/cli/qgolog)).

top_dir(Top) :-
    module_property(test_device, file(File)),
    file_directory_name(File, TestDir),
    file_directory_name(TestDir, Top).

example_device(Initial, Words) :-
    top_dir(Top),
    directory_file_path(Top, 'examples/device_sim.py', Script),
    Words = [python3, Script, '--initial', Initial].

test_device(Name, [python3, Script]) :-
    top_dir(Top),
    format(atom(Rel), 'test/devices/~w.py', [Name]),
    directory_file_path(Top, Rel, Script).

%   The devices that answer get 60 s per answer, far above what they
%   need (well under a second), so a slow or busy machine cannot fail a
%   test; only the device that never answers gets a short timeout.
paper_request(Device, Timeout, Request) :-
    paper_scale(S),
    Request = _{scale:S, goal:[large, zero, small, small, large],
                model:interval, noise:0, observe_cost:0.05, max_steps:100,
                device:Device, device_timeout:Timeout}.

:- begin_tests(device_protocol).

test(device_command_words) :-
    command_words("python3 examples/device_sim.py --initial 5,3", W1),
    assertion(W1 == [python3, 'examples/device_sim.py', '--initial', '5,3']),
    command_words("prog 'a b' \"c \\\"d\\\"\" e'f g'", W2),
    assertion(W2 == [prog, 'a b', 'c "d"', 'ef g']).

test(device_command_unclosed_quote, [error(qgolog(bad_device_command(_)))]) :-
    command_words("prog 'a b", _).

test(device_example_requests) :-
    example_device('5,0', Words),
    setup_call_cleanup(
        device_open(Words, [timeout(60)], D),
        ( device_request(D, _{do:observe, column:1}, O1),
          device_request(D, _{do:move, from:2, to:1}, O2),
          device_request(D, _{do:move, from:1, to:2}, O3),
          device_request(D, _{do:observe, column:2}, O4),
          device_request(D, _{do:counts}, O5),
          device_request(D, _{do:dance}, O6)
        ),
        device_close(D)),
    assertion(O1 = ok(_{quality:medium})),
    assertion(O2 = ok(_{ok:false})),
    assertion(O3 = ok(_{ok:true})),
    assertion(O4 = ok(_{quality:small})),
    assertion(O5 = ok(_{counts:[4, 1]})),
    assertion(O6 = ok(_{error:_})).

test(device_online_run_matches_simulation) :-
    example_device('5,3,0,7,10', Words),
    atomic_list_concat(Words, ' ', Command),
    paper_request(Command, 60, Req),
    online_solve(Req, R),
    assertion(R.stopped == goal),
    assertion(R.final == [9, 0, 3, 3, 10]),
    assertion(R.achieved == [true, true, true, true, true]),
    del_dict(device, Req, _, Req1),
    del_dict(device_timeout, Req1, _, Req2),
    online_solve(Req2.put(_{initial:[5, 3, 0, 7, 10], seed:1}), RS),
    assertion(RS.events =@= R.events).

test(device_exits_at_once) :-
    test_device(exits, Words),
    atomic_list_concat(Words, ' ', Command),
    paper_request(Command, 60, Req),
    online_solve(Req, R),
    assertion(R.stopped == device_fault),
    assertion(sub_string(R.fault, _, _, _, "closed")),
    assertion(R.final == null),
    assertion(R.moves == 0).

test(device_answers_garbage) :-
    test_device(garbage, Words),
    atomic_list_concat(Words, ' ', Command),
    paper_request(Command, 60, Req),
    online_solve(Req, R),
    assertion(R.stopped == device_fault),
    assertion(sub_string(R.fault, _, _, _, "malformed JSON")).

test(device_never_answers) :-
    test_device(sleeper, Words),
    atomic_list_concat(Words, ' ', Command),
    paper_request(Command, 0.5, Req),
    online_solve(Req, R),
    assertion(R.stopped == device_fault),
    assertion(sub_string(R.fault, _, _, _, "did not answer within 0.5 s")).

test(device_dies_in_the_middle) :-
    test_device(dies_later, Words),
    atomic_list_concat(Words, ' ', Command),
    paper_request(Command, 60, Req),
    online_solve(Req, R),
    assertion(R.stopped == device_fault),
    assertion(R.observations == 2),
    length(R.events, 3),
    last(R.events, Last),
    assertion(get_dict(fault, Last, _)).

test(device_wrong_answer) :-
    paper_request('python3 -c "import sys; sys.stdin.readline(); print(\'{\\"quality\\": \\"huge\\"}\')"', 60, Req),
    online_solve(Req, R),
    assertion(R.stopped == device_fault),
    assertion(sub_string(R.fault, _, _, _, "unexpected answer")).

test(device_missing_program, [error(qgolog(device_start(_, _)))]) :-
    paper_request('no_such_device_program_qgolog', 60, Req),
    online_solve(Req, _).

:- end_tests(device_protocol).

cli(Argv, Status, Out) :-
    cli_run(Argv, Status, Out).

:- begin_tests(device_cli).

test(device_cli_example) :-
    example_device('5,3,0,7,10', Words),
    atomic_list_concat(Words, ' ', Command),
    cli([online, '--goal', 'L,Z,S,S,L', '--device', Command], 0, Out),
    assertion(sub_string(Out, _, _, _, "Final true counts: 9 0 3 3 10")).

test(device_cli_fault_exit_2) :-
    test_device(garbage, Words),
    atomic_list_concat(Words, ' ', Command),
    cli([online, '--goal', 'L,Z,S,S,L', '--device', Command], 2, Out),
    assertion(sub_string(Out, _, _, _, "Stopped: device_fault")).

test(device_cli_timeout_flag) :-
    test_device(sleeper, Words),
    atomic_list_concat(Words, ' ', Command),
    cli([online, '--goal', 'L,Z', '--device', Command, '--device-timeout', '0.3',
         '--format', json], 2, Out),
    assertion(sub_string(Out, _, _, _, "\"stopped\":\"device_fault\"")).

test(device_cli_bad_timeout) :-
    cli([online, '--goal', 'L,Z', '--device', 'python3', '--device-timeout', '0'], 2, _).

:- end_tests(device_cli).
