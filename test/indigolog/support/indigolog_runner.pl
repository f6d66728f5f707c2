/*  Run one program of a domain under a real IndiGolog checkout, without a terminal.

    swipl test/indigolog/support/indigolog_runner.pl INDIGOLOG_DIR main|vanilla \
          DOMAIN_FILE PROC [--sensing FILE] [--exog FILE] [--timeout SECONDS]

    Loads IndiGolog's own config.pl and either its main interpreter
    (interpreters/indigolog.pl with eval/eval_bat.pl) or its vanilla one
    (interpreters/indigolog_plain.pl), then DOMAIN_FILE, and runs
    indigolog(PROC).  This file stands in for IndiGolog's environment only:

    - every action IndiGolog sends for execution is written on standard
      output with write/1, one per line (what ask_execute/2 and the
      simulator device print), nothing else goes to standard output;
      IndiGolog's own logging goes to standard error;
    - the outcome of a sensing action is the next term of the --sensing
      file (one term per line, with or without a full stop);
    - the --exog file holds lines `after(N, Action).`: the exogenous Action
      happens after the Nth executed action (N = 0: before the first).
      Under the main interpreter it is posted as the environment manager
      posts it (pending(exog_action(A))); under the vanilla one it is what
      exog_occurs/1 returns at the next step.

    Exit status: 0 the program ended, 1 it could not go on ("no execution"),
    3 an error, 4 the time limit.  The last line on standard error is
    `indigolog_runner: status(S) actions(N) cpu(Seconds)`.

    Nothing here comes from IndiGolog: it only calls indigolog/1 (vanilla)
    or initialize/1, indigolog/2 and finalize/1 (main) and replaces the
    environment manager's three entry points.
*/

:- module(indigolog_runner, []).

:- initialization(main, main).

:- use_module(library(readutil)).
:- use_module(library(time)).
:- use_module(library(lists)).

:- dynamic runner_sensing/1, runner_exog/2, runner_count/1, runner_mode/1.

main(Argv) :-
    (   Argv = [Dir, Mode, Domain, ProcText|Opts],
        memberchk(Mode, [main, vanilla])
    ->  true
    ;   format(user_error, "usage: indigolog_runner.pl INDIGOLOG_DIR main|vanilla DOMAIN PROC [--sensing F] [--exog F] [--timeout S]~n", []),
        halt(2)
    ),
    options(Opts, Sensing, Exog, Timeout),
    load_outcomes(Sensing),
    load_exog(Exog),
    assertz(runner_count(0)),
    assertz(runner_mode(Mode)),
    term_string(Proc, ProcText),
    load_indigolog(Dir, Mode, Domain),
    statistics(cputime, T0),
    set_output(user_error),
    catch(call_with_time_limit(Timeout, run(Mode, Proc, Status0)),
          E, error_status(E, Status0)),
    statistics(cputime, T1),
    Cpu is T1 - T0,
    runner_count(N),
    flush_output(user_output),
    format(user_error, "~nindigolog_runner: status(~w) actions(~d) cpu(~3f)~n",
           [Status0, N, Cpu]),
    status_code(Status0, Code),
    halt(Code).

error_status(time_limit_exceeded, timeout) :- !.
error_status(no_sensing_outcome(_), error) :- !.     % already said
error_status(E, error) :-
    print_message(error, E).

status_code(ended, 0).
status_code(no_execution, 1).
status_code(error, 3).
status_code(timeout, 4).

options([], none, none, 60).
options(['--sensing', F|T], F, X, L) :- !, options(T, _, X, L).
options(['--exog', F|T], S, F, L) :- !, options(T, S, _, L).
options(['--timeout', A|T], S, X, L) :- !, atom_number(A, L), options(T, S, X, _).
options([O|_], _, _, _) :-
    format(user_error, "indigolog_runner: unknown option ~w~n", [O]),
    halt(2).

load_outcomes(none) :- !.
load_outcomes(File) :-
    forall(file_term(File, T), assertz(runner_sensing(T))).

load_exog(none) :- !.
load_exog(File) :-
    forall(file_term(File, T),
           (   T = after(N, A), integer(N)
           ->  assertz(runner_exog(N, A))
           ;   format(user_error, "indigolog_runner: bad exog line ~q~n", [T]),
               halt(2)
           )).

%   one term per non-blank line, the full stop optional
file_term(File, T) :-
    read_file_to_string(File, S, []),
    split_string(S, "\n", "", Lines),
    member(L0, Lines),
    split_string(L0, "", " \t\r", [L1]),
    L1 \== "",
    \+ sub_string(L1, 0, _, _, "%"),
    (   sub_string(L1, _, 1, 0, ".")
    ->  L2 = L1
    ;   string_concat(L1, ".", L2)
    ),
    term_string(T, L2).

%   IndiGolog wants its own directory as the working directory
load_indigolog(Dir0, Mode, Domain0) :-
    absolute_file_name(Dir0, Dir),
    absolute_file_name(Domain0, Domain),
    working_directory(_, Dir),
    style_check(-singleton),
    style_check(-discontiguous),
    %  the environment manager's entry points are replaced below
    dynamic([ user:execute_action/4, user:initialize/1, user:finalize/1,
              user:exog_occurs/1, user:execute/2,
              %  declarations eval_bat requires at least one clause of
              user:cache/1, user:rel_fluent/1, user:fun_fluent/1,
              user:prim_fluent/1, user:proc/2, user:rule/3 ]),
    consult(user:'config.pl'),
    (   Mode == main
    ->  consult(user:'interpreters/indigolog.pl'),
        consult(user:'eval/eval_bat.pl')
    ;   consult(user:'interpreters/indigolog_plain.pl')
    ),
    consult(user:Domain),
    install_environment(Mode).

install_environment(main) :-
    retractall(user:execute_action(_, _, _, _)),
    assertz((user:execute_action(A, _H, N, SR) :- runner_execute(A, N, SR))),
    retractall(user:initialize(env_manager)),
    assertz(user:initialize(env_manager)),
    retractall(user:finalize(env_manager)),
    assertz(user:finalize(env_manager)).
install_environment(vanilla) :-
    retractall(user:execute(_, _)),
    assertz((user:execute(A, SR) :- runner_execute(A, _, SR))),
    retractall(user:exog_occurs(_)),
    assertz((user:exog_occurs(A) :- runner_exog_occurs(A))).

runner_execute(A, N, SR) :-
    retract(runner_count(N0)),
    N is N0 + 1,
    assertz(runner_count(N)),
    format(user_output, "~w~n", [A]),
    flush_output(user_output),
    (   is_sensing(A)
    ->  next_outcome(A, SR)
    ;   SR = ok
    ),
    post_exog(N).

is_sensing(A) :-
    runner_mode(main),
    !,
    user:sensing_action(A, _).
is_sensing(A) :-
    catch(user:senses(A, _), _, fail).

next_outcome(A, SR) :-
    (   retract(runner_sensing(SR))
    ->  true
    ;   format(user_error, "indigolog_runner: no sensing outcome left for ~w~n", [A]),
        throw(no_sensing_outcome(A))
    ).

%   main interpreter: exogenous actions are posted after the Nth action
post_exog(N) :-
    runner_mode(main),
    !,
    forall(retract(runner_exog(N, X)), post_one(X)).
post_exog(_).

post_one(X) :-
    (   user:exog_action(X)
    ->  asserta(user:pending(exog_action(X)))
    ;   format(user_error, "indigolog_runner: ~w is not an exogenous action, ignored~n", [X])
    ).

%   vanilla interpreter: exog_occurs/1 returns the first event due
runner_exog_occurs(X) :-
    runner_count(N),
    runner_exog(M, X0),
    M =< N,
    !,
    retract(runner_exog(M, X0)),
    X = X0.

run(vanilla, Proc, Status) :-
    (   user:indigolog(Proc)
    ->  Status = ended
    ;   Status = no_execution
    ).
run(main, Proc, Status) :-
    user:initialize(indigolog),
    forall(retract(runner_exog(0, X)), post_one(X)),
    (   user:indigolog(Proc, [])
    ->  (   catch(user:failed_program(_, _), _, fail)
        ->  Status = no_execution
        ;   Status = ended
        )
    ;   Status = no_execution
    ),
    ignore(user:finalize(indigolog)).
