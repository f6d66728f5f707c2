/*  QGolog's run next to IndiGolog's plain interpreter (not a test).

        swipl -p library=prolog bench/bench_indigolog.pl [INDIGOLOG_DIR]

    A ConGolog program with prioritized interrupts (400 actions: count up,
    ring every 7th step, come down two when at 5) in a domain of our own,
    written once in QGolog's syntax and once in IndiGolog's (with
    execute/2 printing the action).  Runs `qgolog run --vanilla` and, when
    INDIGOLOG_DIR (a checkout of github ai-krml-uoft/indigolog) is given,
    IndiGolog's interpreters/indigolog_plain.pl on the same machine, and
    prints both times and whether the actions printed are the same.
*/

:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(statistics)).
:- use_module(library(apply)).
:- use_module(library(yall)).

:- initialization(main, main).

domain('prim_action(up). prim_action(down). prim_action(ring).
poss(up, true). poss(down, true). poss(ring, true).
prim_fluent(n). initially(n, 0). prim_fluent(t). initially(t, 0).
causes_val(up, n, V, V is n + 1).
causes_val(down, n, V, V is n - 1).
causes_val(up, t, V, V is t + 1).
causes_val(down, t, V, V is t + 1).
causes_val(ring, t, V, V is t + 1).
proc(main, prioritized_interrupts([interrupt(and(n >= 5, t < 400), [down, down]),
                                   interrupt(and(0 =:= t mod 7, t < 400), ring),
                                   interrupt(t < 400, up)])).
').

indigolog_glue(Dir, Glue) :-
    format(string(Glue),
           ":- ['~w/interpreters/indigolog_plain.pl'].~n\c
            subv(X1, X2, T1, T2) :- var(T1), T1 == X1, !, T2 = X2.~n\c
            subv(_, _, T1, T2) :- var(T1), !, T2 = T1.~n\c
            subv(X1, X2, T1, T2) :- T1 == X1, !, T2 = X2.~n\c
            subv(X1, X2, T1, T2) :- T1 =.. [F|L1], maplist(subv(X1, X2), L1, L2), T2 =.. [F|L2].~n\c
            execute(A, _) :- write(A), nl.~n\c
            exog_occurs(_) :- fail.~nexog_action(_) :- fail.~n", [Dir]).

main :-
    current_prolog_flag(argv, Argv),
    bench(Argv).

bench(Argv) :-
    source_file(main, Me),
    file_directory_name(Me, BenchDir),
    directory_file_path(BenchDir, '../bin/qgolog', QGolog),
    domain(Text),
    tmp_file_stream(text, QFile, S1),
    write(S1, Text),
    close(S1),
    timed(QGolog, [run, QFile, '--vanilla'], QOut, QT),
    split_string(QOut, "\n", "", QLines0),
    exclude(==(""), QLines0, QLines),
    length(QLines, QN),
    format("qgolog run --vanilla: ~D actions in ~2f s (wall, with start-up)~n", [QN, QT]),
    (   Argv = [Dir|_],
        exists_directory(Dir)
    ->  indigolog_glue(Dir, Glue),
        tmp_file_stream(text, IFile, S2),
        format(S2, "~s~w", [Glue, Text]),
        close(S2),
        timed(path(swipl), ['-q', '-g', 'indigolog(main)', '-t', halt, IFile], IOut, IT),
        split_string(IOut, "\n", "", ILines0),
        exclude([L]>>( L == "" ; sub_string(L, _, _, 0, "actions.") ), ILines0, ILines),
        length(ILines, IN),
        format("IndiGolog indigolog_plain.pl: ~D actions in ~2f s (wall, with start-up)~n",
               [IN, IT]),
        (   ILines == QLines
        ->  format("same actions printed~n")
        ;   format("the actions printed DIFFER~n")
        ),
        delete_file(IFile)
    ;   format("(give an IndiGolog checkout as argument to time IndiGolog too)~n")
    ),
    delete_file(QFile).

timed(Exe, Args, Out, Seconds) :-
    get_time(T0),
    process_create(Exe, Args, [stdout(pipe(O)), stderr(null), process(Pid)]),
    read_string(O, _, Out),
    close(O),
    process_wait(Pid, _),
    get_time(T1),
    Seconds is T1 - T0.
