:- module(qgolog_golog_device,
          [ device_open/3,              % +Command, +Options, -Device
            device_request/3,           % +Device, +Request, -Outcome
            device_close/1,             % +Device
            command_words/2             % +Command, -Words
          ]).

/** <module> A line protocol to an external device program

A real robot (or another simulator) can stand in for a simulated
environment: QGolog starts the device program and speaks to it one JSON
object per line, a request on the program's stdin, one reply line on its
stdout.  This module knows only the transport; what the requests mean is
up to the caller (see docs/ONLINE.md for the moving-blocks requests).

The command is split into words (command_words/2: blanks separate words,
single or double quotes group them, `\"` inside double quotes, no other
shell syntax) and started
directly with process_create/3 -- never through a shell.  The first word
is the program, looked up on PATH unless it contains a `/`.

Every request waits at most the timeout for the reply line
(wait_for_input/3 on the pipe, so a silent device can never hang the
run).  device_request/3 never throws for device misbehaviour; it gives

    ok(Dict)              the reply, a JSON object (strings as atoms)
    fault(timeout(T))     no reply line within T seconds
    fault(closed)         the device closed its output or died
    fault(malformed(L))   the reply line L is not a JSON object

    ?- device_open('python3 examples/device_sim.py --initial 1,2', [], D),
       device_request(D, _{do:observe, column:1}, R),
       device_close(D).
    R = ok(_{quality:small}).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).

:- multifile prolog:message//1.

%!  device_open(+Command, +Options, -Device) is det.
%
%   Start the device program Command (an atom or string, split by
%   command_words/2, or a list of words).  Options: `timeout(Seconds)`
%   for every reply (default 5).  Device is an opaque term for
%   device_request/3 and device_close/1.
%
%   @error qgolog(bad_device_command(Command)) for an empty command;
%   qgolog(device_start(Command, Why)) when it cannot be started.

device_open(Command, Options, Device) :-
    must_be(list, Options),
    option(timeout(Timeout), Options, 5),
    must_be(number, Timeout),
    (   Timeout > 0
    ->  true
    ;   domain_error(positive_timeout, Timeout)
    ),
    (   is_list(Command)
    ->  maplist(text_atom, Command, Words)
    ;   command_words(Command, Words)
    ),
    (   Words = [Program|Args]
    ->  true
    ;   throw(error(qgolog(bad_device_command(Command)), _))
    ),
    (   sub_atom(Program, _, _, _, '/')
    ->  Exe = file(Program)
    ;   Exe = path(Program)
    ),
    catch(process_create(Exe, Args,
                         [ stdin(pipe(In)), stdout(pipe(Out)),
                           stderr(std), process(Pid)
                         ]),
          E,
          throw(error(qgolog(device_start(Command, E)), _))),
    set_stream(In, encoding(utf8)),
    set_stream(Out, encoding(utf8)),
    set_stream(In, buffer(line)),
    Device = device(Pid, In, Out, Timeout).

text_atom(T, A) :-
    must_be(text, T),
    atom_string(A, T).

%!  device_request(+Device, +Request:dict, -Outcome) is det.
%
%   Send Request as one JSON line and read one reply line (module
%   documentation for Outcome).

device_request(device(_, In, Out, Timeout), Request, Outcome) :-
    must_be(dict, Request),
    (   catch(send_line(In, Request), _, fail)
    ->  reply(Out, Timeout, Outcome)
    ;   Outcome = fault(closed)
    ).

send_line(In, Request) :-
    with_output_to(string(Line), json_write_dict(current_output, Request, [width(0)])),
    format(In, "~s~n", [Line]),
    flush_output(In).

reply(Out, Timeout, Outcome) :-
    (   catch(wait_for_input([Out], Ready, Timeout), _, fail)
    ->  (   Ready == []
        ->  Outcome = fault(timeout(Timeout))
        ;   catch(read_line_to_string(Out, Line), _, Line = end_of_file),
            line_outcome(Line, Outcome)
        )
    ;   Outcome = fault(closed)
    ).

line_outcome(end_of_file, fault(closed)) :-
    !.
line_outcome(Line, Outcome) :-
    (   catch(atom_json_dict(Line, Dict, [value_string_as(atom)]), _, fail),
        is_dict(Dict)
    ->  Outcome = ok(Dict)
    ;   Outcome = fault(malformed(Line))
    ).

%!  device_close(+Device) is det.
%
%   Close the pipes (the device sees end of input and should exit), wait
%   a moment for it, and kill it if it is still running.

device_close(device(Pid, In, Out, _)) :-
    catch(close(In), _, true),
    catch(close(Out), _, true),
    (   exited_within(Pid, 10)
    ->  true
    ;   catch(process_kill(Pid, 9), _, true),
        catch(process_wait(Pid, _), _, true)
    ).

%   exited_within(+Pid, +Polls): the process ended within Polls times
%   50 ms (process_wait/3 honours only timeout 0 on Unix, so we poll).
exited_within(Pid, Polls) :-
    catch(process_wait(Pid, Status, [timeout(0)]), _, Status = gone),
    (   Status \== timeout
    ->  true
    ;   Polls > 0
    ->  sleep(0.05),
        Polls1 is Polls - 1,
        exited_within(Pid, Polls1)
    ).

%!  command_words(+Command:text, -Words:list(atom)) is det.
%
%   Split a command line into words: blanks separate words; a part in
%   single or double quotes is kept whole (quotes removed; inside double
%   quotes `\"` stands for `"` and `\\` for `\`); nothing else is
%   special.
%
%   @error qgolog(bad_device_command(Command)) for an unclosed quote.

command_words(Command, Words) :-
    must_be(text, Command),
    string_codes(Command, Codes),
    (   phrase(words(Words), Codes)
    ->  true
    ;   throw(error(qgolog(bad_device_command(Command)), _))
    ).

words(Ws) -->
    blanks,
    (   word(Cs)
    ->  { atom_codes(W, Cs), Ws = [W|Ws1] },
        words(Ws1)
    ;   { Ws = [] }
    ).

blanks --> [C], { code_type(C, space) }, !, blanks.
blanks --> [].

word([C|Cs]) --> part([C|Cs0]), !, word_rest(Cs1), { append(Cs0, Cs1, Cs) }.

word_rest(Cs) --> part(Cs0), !, word_rest(Cs1), { append(Cs0, Cs1, Cs) }.
word_rest([]) --> [].

part(Cs) --> [0'"], !, quoted(0'", Cs).
part(Cs) --> [0''], !, quoted(0'', Cs).
part([C]) --> [C], { \+ code_type(C, space) }.

quoted(Q, []) --> [Q], !.
quoted(0'", [C|Cs]) --> [0'\\, C], { memberchk(C, [0'", 0'\\]) }, !, quoted(0'", Cs).
quoted(Q, [C|Cs]) --> [C], quoted(Q, Cs).

prolog:message(error(qgolog(bad_device_command(Command)), _)) -->
    [ 'Bad device command ~q: give the program and its arguments as words (quotes must be closed).'-[Command] ].
prolog:message(error(qgolog(device_start(Command, E)), _)) -->
    { (   E = error(Formal, _)
      ->  true
      ;   Formal = E
      )
    },
    [ 'Cannot start the device ~q (~q).'-[Command, Formal] ].
