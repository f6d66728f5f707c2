/*  Entry point of bin/qgolog: runs qgolog_main/1 on the command line,
    once the running SWI-Prolog is known to be the one pack.pl needs.  */

:- use_module(library(qgolog/pack/info)).
:- use_module(library(qgolog/cli/qgolog)).
:- initialization(main, main).

main(Argv) :-
    catch(prolog_version_check, E,
          ( print_message(error, E),
            halt(2) )),
    qgolog_main(Argv, Status),
    halt(Status).
