:- module(qgolog_cli,
          [ qgolog_main/2,              % +Argv, -ExitStatus
            cli_fail/1,                 % +Message
            cli_output_file/1           % +File
          ]).

/** <module> The qgolog command line: one clause per subcommand

Each subcommand lives in a module of its own under `prolog/qgolog/cli/` and exports
`cmd_<name>(+Argv)`.  A subcommand returns normally for exit status 0, throws
`qgolog_exit(Status)` to end with another status, or throws an error term,
which is printed as one sentence (via print_message/2) with exit status 2.
Errors are caught with their backtrace only to locate an arithmetic error
in a domain file's clauses (library(qgolog/cli/domain_errors)); the
backtrace itself is never printed.
*/

:- use_module(library(lists)).
:- use_module(library(qgolog/cli/help)).
:- use_module(library(qgolog/cli/cli_messages)).
:- use_module(library(qgolog/cli/domain_errors)).
:- use_module(library(prolog_stack)).

%!  qgolog_main(+Argv:list(atom), -Status:integer) is det.
%
%   Run the subcommand named by the head of Argv.  Errors never escape:
%   they are printed and turned into exit status 2.

qgolog_main(Argv, Status) :-
    % The backtrace must be deep enough to reach the engine's frames that
    % name the domain file (20 frames by default); the flag is the
    % calling thread's own and is restored.
    current_prolog_flag(backtrace_depth, Depth0),
    Depth is max(Depth0, 60),
    setup_call_cleanup(set_prolog_flag(backtrace_depth, Depth),
                       catch_with_backtrace(dispatch(Argv), Caught,
                                            caught_status(Caught, Status)),
                       set_prolog_flag(backtrace_depth, Depth0)),
    (   var(Status)
    ->  Status = 0
    ;   true
    ).

caught_status(qgolog_exit(Status), Status) :-
    !.
%   The reader of the output went away (`qgolog paper | head`): stop
%   quietly, as command-line tools do on SIGPIPE.
caught_status(error(io_error(write, user_output), context(_, 'Broken pipe')), 141) :-
    !.
caught_status(unwind(halt(Status)), Status) :-
    !.
caught_status(E0, 2) :-
    (   domain_runtime_error(E0, E1)
    ->  E = E1
    ;   error_without_backtrace(E0, E)
    ),
    print_message(error, E).

dispatch([]) :-
    !,
    usage(user_error),
    throw(qgolog_exit(2)).
dispatch([Cmd|Args]) :-
    (   command(Cmd, Module, Pred)
    ->  load_command_module(Module),
        (   asks_help(Args)
        ->  command_help(current_output, Cmd, Module)
        ;   plain_integer_flags(Module, Args),
            call(Module:Pred, Args)
        )
    ;   help_word(Cmd)
    ->  help_topic(Args)
    ;   throw(error(qgolog(unknown_command(Cmd)), _))
    ).

%   argv_options/4 reads integer flags with Prolog's number syntax, so
%   `--count 0x5` would be 5 and `--max-nodes 5_000` 5000: a number
%   flag must be written with decimal digits (and a sign for integers).
plain_integer_flags(Module, Args) :-
    plain_integer_flags_(Args, Module).

plain_integer_flags_([], _).
plain_integer_flags_(['--'|_], _) :-
    !.
plain_integer_flags_([Arg|Args], Module) :-
    (   atom(Arg),
        atom_concat('--', Spelled, Arg),
        Spelled \== ''
    ->  (   sub_atom(Spelled, B, _, A, '=')
        ->  sub_atom(Spelled, 0, B, _, Name0),
            sub_atom(Spelled, _, A, 0, Value),
            Rest = Args
        ;   Name0 = Spelled,
            Args = [Value0|Rest0],
            flag_type(Module, Name0, Type),
            \+ Type == boolean
        ->  Value = Value0,
            Rest = Rest0
        ;   Value = none,
            Rest = Args
        ),
        (   Value \== none,
            flag_type(Module, Name0, Type1),
            integer_type(Type1, Signed)
        ->  check_plain_integer(Spelled, Name0, Value, Signed)
        ;   true
        ),
        plain_integer_flags_(Rest, Module)
    ;   plain_integer_flags_(Args, Module)
    ).

flag_type(Module, Spelled, Type) :-
    atomic_list_concat(Parts, '-', Spelled),
    atomic_list_concat(Parts, '_', Name),
    catch(Module:opt_type(Name, _, Type), error(existence_error(_, _), _), fail),
    !.

integer_type(integer, signed).
integer_type(nonneg, unsigned).
integer_type(natural, unsigned).
integer_type(positive_integer, unsigned).
integer_type(between(L, H), unsigned) :-
    integer(L),
    integer(H).

check_plain_integer(_, Name, Value, Signed) :-
    atom_codes(Value, Codes0),
    (   Signed == signed,
        Codes0 = [0'-|Codes]
    ->  true
    ;   Codes = Codes0
    ),
    (   Codes = [_|_],
        forall(member(C, Codes), between(0'0, 0'9, C))
    ->  true
    ;   format(string(M), "--~w: \"~w\" is not a whole number written with digits, e.g. 12.", [Name, Value]),
        throw(error(qgolog(cli(M)), _))
    ).

%   `qgolog help` lists the commands; `qgolog help solve` is `qgolog
%   solve --help`.
help_topic([]) :-
    usage(current_output).
help_topic([Cmd|_]) :-
    (   command(Cmd, Module, _)
    ->  load_command_module(Module),
        command_help(current_output, Cmd, Module)
    ;   throw(error(qgolog(unknown_command(Cmd)), _))
    ).

%   A help flag anywhere before `--` asks for the command's help, also
%   after a positional word (`qgolog figure tree --help`).  argv_options/4
%   answers these with usage and halt(0), which would end the whole
%   process when qgolog_main/2 runs in-process, or rejects them.
asks_help(Args) :-
    append(Before, After, Args),
    (   After = ['--'|_]
    ->  !,
        fail
    ;   After = [Flag|_],
        help_flag(Flag)
    ),
    \+ option_value_slot(Before),
    !.

%   The argument after a bare `--flag` may be its value (`--proc -h`
%   names a procedure -h); do not read that as a help flag.
option_value_slot(Before) :-
    last(Before, Prev),
    sub_atom(Prev, 0, _, _, '--'),
    \+ sub_atom(Prev, _, _, _, '='),
    \+ sub_atom(Prev, 0, _, _, '--no-'),
    Prev \== '--help'.
help_flag('--help').
help_flag('-h').
help_flag('-?').

help_word(help).
help_word('--help').
help_word('-h').

%!  command(?Name, ?Module, ?Predicate) is nondet.
%
%   The subcommands.  Modules are loaded when the command is used.

command(run,        qgolog_cli_run,        cmd_run).
command(paper,      qgolog_cli_paper,      cmd_paper).
command(beliefs,    qgolog_cli_beliefs,    cmd_beliefs).
command(solve,      qgolog_cli_solve,      cmd_solve).
command(online,     qgolog_cli_online,     cmd_online).
command(serve,      qgolog_cli_serve,      cmd_serve).
command(figure,     qgolog_cli_figure,     cmd_figure).
command(experiment, qgolog_cli_experiment, cmd_experiment).
command(version,    qgolog_cli_version,    cmd_version).
command('--version', qgolog_cli_version,   cmd_version).

load_command_module(Module) :-
    atom_concat(qgolog_cli_, Base, Module),
    atom_concat('qgolog/cli/cmd_', Base, Path),
    use_module(library(Path)).

usage(Stream) :-
    format(Stream, "usage: qgolog COMMAND [OPTIONS]   (qgolog COMMAND --help for its options)~n~n", []),
    forall(command_summary(Cmd, Text),
           format(Stream, "  ~w~t~14|~w~n", [Cmd, Text])).

command_summary(run,        "run a procedure of a domain file offline").
command_summary(paper,      "the paper's Tables 1-5, recomputed").
command_summary(beliefs,    "belief degrees for a column first seen with N blocks").
command_summary(solve,      "plan one moving-blocks scenario and run it in the world").
command_summary(online,     "act, sense and replan against a world or a device").
command_summary(serve,      "the web explorer").
command_summary(figure,     "write the paper's figures as SVG").
command_summary(experiment, "exact success rates over all scenarios").
command_summary(version,    "print the version (also --version)").

%!  cli_fail(+Message) is det.
%
%   End the command with exit status 2 and the one-line Message, a
%   string or `format(Format, Args)`.

cli_fail(format(Format, Args)) :-
    !,
    format(string(Message), Format, Args),
    throw(error(qgolog(cli(Message)), _)).
cli_fail(Message) :-
    throw(error(qgolog(cli(Message)), _)).

%!  cli_output_file(+File) is det.
%
%   Check that File can be written: not a directory, in a directory
%   that exists and is writable; else end with exit status 2 and one
%   sentence.

cli_output_file(File) :-
    (   exists_directory(File)
    ->  cli_fail(format("Cannot write ~w: it is a directory.", [File]))
    ;   file_directory_name(File, Dir),
        \+ exists_directory(Dir)
    ->  cli_fail(format("Cannot write ~w: there is no directory ~w.", [File, Dir]))
    ;   access_file(File, write)
    ->  true
    ;   cli_fail(format("Cannot write ~w: permission denied.", [File]))
    ).
