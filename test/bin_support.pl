:- module(bin_support,
          [ bin_run/4                   % +Args, -Out, -Err, -Status
          ]).

/** <module> Running bin/qgolog as a process from the tests
*/

:- use_module(library(process)).
:- use_module(library(readutil)).

%!  bin_run(+Args:list, -Out:string, -Err:string, -Status:integer) is det.
%
%   Run `bin/qgolog Args` as a process; Out and Err are its whole
%   standard output and error, Status its exit code.

bin_run(Args, Out, Err, Status) :-
    absolute_file_name(qgolog('bin/qgolog'), Exe, [access(execute)]),
    process_create(Exe, Args,
                   [ stdout(pipe(O)), stderr(pipe(E)), process(Pid) ]),
    read_string(O, _, Out),
    read_string(E, _, Err),
    close(O),
    close(E),
    process_wait(Pid, exit(Status)).
