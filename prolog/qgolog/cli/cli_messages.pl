:- module(qgolog_cli_messages, []).

/** <module> Messages of the command line front end

Renders the errors raised by the CLI itself as one sentence each.  Errors of
lower layers carry their own prolog:message//1 clauses beside the code that
raises them.
*/

:- multifile prolog:message//1.

prolog:message(error(qgolog(unknown_command(Cmd)), _)) -->
    [ 'Unknown command "~w"; try "qgolog help".'-[Cmd] ].
prolog:message(error(qgolog(cli(Message)), _)) -->
    [ '~w'-[Message] ].
%   Raised by the engine's front ends (run, online --domain); the clause
%   lives here, loaded by every command, so each of them renders it.
prolog:message(error(qgolog(no_procedure(Text)), _)) -->
    [ 'The domain has no procedure ~w.'-[Text] ].
