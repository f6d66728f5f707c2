:- module(cli_capture,
          [ cli_run/3,                  % +Argv, -Status, -Out
            cli_run/4                   % +Argv, -Status, -Out, -Err
          ]).

/** <module> Running the qgolog command line in-process, for tests

The tests of the commands call qgolog_main/2 with the standard output
captured as a string, and the standard error captured too (cli_run/4) or
thrown away (cli_run/3).
*/

:- use_module(library(readutil)).
:- use_module(library(qgolog/cli/qgolog)).

%!  cli_run(+Argv, -Status, -Out:string) is det.
%
%   Run `qgolog Argv`; Out is what it printed, its error output is
%   discarded.

cli_run(Argv, Status, Out) :-
    setup_call_cleanup(open_null_stream(Null),
                       capture(Argv, Status, Out, Null),
                       close(Null)).

%!  cli_run(+Argv, -Status, -Out:string, -Err:string) is det.
%
%   Run `qgolog Argv`; Out and Err are what it printed on standard
%   output and standard error.

cli_run(Argv, Status, Out, Err) :-
    setup_call_cleanup(
        tmp_file_stream(text, ErrFile, ErrStream),
        ( capture(Argv, Status, Out, ErrStream),
          close(ErrStream),
          read_file_to_string(ErrFile, Err, [])
        ),
        ( close(ErrStream, [force(true)]),
          delete_file(ErrFile)
        )).

capture(Argv, Status, Out, ErrStream) :-
    stream_property(OldErr, alias(user_error)),
    with_output_to(string(Out),
                   setup_call_cleanup(set_stream(ErrStream, alias(user_error)),
                                      qgolog_main(Argv, Status),
                                      set_stream(OldErr, alias(user_error)))).
