:- module(qgolog_cli_time_limit,
          [ time_limit_option/2,        % +Options, -Limit
            call_within_limit/3         % +What, +Limit, :Goal
          ]).

/** <module> --time-limit SECONDS for the commands that plan

`qgolog solve` and `qgolog experiment` take `--time-limit SECONDS`, like
the web server: a run that takes longer is stopped and ends with one
sentence (exit status 2) instead of running on.

    ?- call_within_limit(solve, 0.1, (repeat, fail)).
    ERROR: qgolog solve stopped after its time limit of 0.1 s; ...
*/

:- use_module(library(option)).
:- use_module(library(time)).
:- use_module(library(qgolog/cli/qgolog)).

:- meta_predicate call_within_limit(+, +, 0).

:- multifile prolog:message//1.

%!  time_limit_option(+Options:list, -Limit) is det.
%
%   Limit is the positive number of seconds of a `time_limit(Seconds)`
%   option, or `none`.
%
%   @error qgolog(cli(Message)) when the limit is not positive.

time_limit_option(Options, Limit) :-
    (   option(time_limit(Limit0), Options)
    ->  (   number(Limit0), Limit0 > 0
        ->  Limit = Limit0
        ;   cli_fail(format("--time-limit must be a positive number of seconds (got ~w).",
                            [Limit0]))
        )
    ;   Limit = none
    ).

%!  call_within_limit(+What:atom, +Limit, :Goal) is semidet.
%
%   Run Goal once; with Limit a number of seconds, stop it when it takes
%   longer.
%
%   @error qgolog(time_limit(What, Limit)) when the time is up.

call_within_limit(_, none, Goal) :-
    !,
    once(Goal).
call_within_limit(What, Limit, Goal) :-
    catch(call_with_time_limit(Limit, Goal), time_limit_exceeded,
          throw(error(qgolog(time_limit(What, Limit)), _))).

prolog:message(error(qgolog(time_limit(What, Limit)), _)) -->
    [ 'qgolog ~w stopped after its time limit of ~w s; give a smaller problem, another planner or a larger --time-limit.'-
      [What, Limit] ].
