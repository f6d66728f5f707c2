:- module(qgolog_cli_serve,
          [ cmd_serve/1                 % +Argv
          ]).

/** <module> qgolog serve: the web explorer

    qgolog serve [--port 8080] [--host 127.0.0.1] [--time-limit 10]

Starts SWI-Prolog's HTTP server with the explorer page and the JSON API
(docs/WEB.md), prints the URL, and serves until interrupted.
*/

:- use_module(library(main)).
:- use_module(library(option)).
:- use_module(library(qgolog/web/server)).
:- use_module(library(qgolog/cli/qgolog)).

opt_type(port,         port,       between(0, 65535)).
opt_type(host,         host,       atom).
opt_type(time_limit, time_limit, number).

opt_help(help(usage), " serve [--port 8080] [--host 127.0.0.1] [--time-limit SECONDS]").
opt_help(port,         "The port to listen on (default 8080; 0 picks a free one)").
opt_help(host,         "The address to bind (default 127.0.0.1, this machine only)").
opt_help(time_limit, "Seconds one request may take before it is answered with an error (default 10)").

%!  cmd_serve(+Argv:list(atom)) is det.
%
%   Start the server and wait; returns only when the server thread
%   ends (never in normal use).

cmd_serve(Argv) :-
    argv_options(Argv, Positional, Options, []),
    (   Positional == []
    ->  true
    ;   fail_with("serve takes no positional arguments (got ~w).", [Positional])
    ),
    option(port(Port0), Options, 8080),
    option(host(Host), Options, '127.0.0.1'),
    option(time_limit(Limit), Options, 10),
    (   Limit > 0
    ->  true
    ;   fail_with("--time-limit must be positive (got ~w).", [Limit])
    ),
    catch(web_server_start([port(Port0), host(Host), time_limit(Limit)], Port),
          error(socket_error(_, Msg), _),
          fail_with("Cannot listen on ~w:~w: ~w.", [Host, Port0, Msg])),
    format("QGolog explorer: http://~w:~w/~n", [Host, Port]),
    flush_output,
    thread_get_message(stop_serving).

fail_with(Format, Args) :-
    format(string(Message), Format, Args),
    cli_fail(Message).
