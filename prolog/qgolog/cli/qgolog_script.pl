/*  Entry point of bin/qgolog: runs qgolog_main/1 on the command line.  */

:- use_module(library(qgolog/cli/qgolog)).
:- initialization(main, main).

main(Argv) :-
    qgolog_main(Argv, Status),
    halt(Status).
