:- module(qgolog_cli_version,
          [ cmd_version/1               % +Argv
          ]).

/** <module> qgolog version, qgolog --version

    $ qgolog --version
    qgolog 0.1.0

Prints the version of pack.pl (read as data by qgolog_pack_info).
*/

:- use_module(library(qgolog/pack/info)).
:- use_module(library(qgolog/cli/qgolog)).

opt_help(help(usage), " version   (or qgolog --version)").

%!  cmd_version(+Argv:list(atom)) is det.
%
%   Print `qgolog VERSION`.  Argv must be empty.
%
%   @error qgolog(cli(Message)) for any argument.

cmd_version([]) :-
    !,
    pack_version(Version),
    format("qgolog ~w~n", [Version]).
cmd_version(Args) :-
    format(string(Message), "version takes no arguments (got ~w).", [Args]),
    cli_fail(Message).
