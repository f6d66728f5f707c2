:- module(qgolog_golog_interpreter,
          [ program_run/4,              % +Domain, +Program, +Options, -Run
            run_actions/2,              % +Run, -Actions
            exog_script_valid/2         % +Domain, +Script
          ]).

/** <module> IndiGolog's online interpreter

program_run/4 executes a program online, as IndiGolog's interpreters do:
one transition at a time (qgolog_golog_trans:trans/6, first solution),
committed once taken (no backtracking over what was executed; lookahead
only inside search/1, searchc/1 and shortest/1).  Each cycle:

  1. the exogenous actions due now happen (option exog/1);
  2. main semantics (interpreters/indigolog.pl): if the program may end
     here, the run ends (`final`); else its first transition is taken;
     vanilla semantics (indigolog_plain.pl): a transition is preferred,
     and the run ends only when there is none and the program is final;
  3. an action is executed: its sensing outcome (for an action that
     senses a fluent: senses/2) comes from the environment, and the
     state is the projected one with the sensed value; a test or another
     step without action only changes the program.

The run ends with `final`, `stuck` (no transition and not final: IndiGolog's
"program fails"), `aborted` (the abort construct), `bound(max_steps(N))`
or `error(E)` (an error of the domain or program, after what was executed).

Options:

  - semantics(main|vanilla) (default main)
  - sensing(Outcomes): the outcomes of the sensing actions, in order
  - device(Device): a qgolog_golog_device device that executes the
    actions (requests {"do":"execute","action":A,"sensing":Bool}; the
    reply's "outcome" is the sensing outcome, its optional "exog" the
    exogenous actions that happened, both terms as strings)
  - exog(Script): a list of after(N, Action): Action happens after the
    Nth executed action (0: before the first step); `wait` makes the
    next scheduled exogenous action happen at once
  - max_steps(N): at most N actions (default 100,000)
  - max_idle(N): at most N transitions in a row without an action
    (default 100,000); past it the program loops without acting and the
    run ends with an error naming the procedure it is in
  - max_nodes(N): the bound of each search (qgolog_golog_trans)

Run is `run(Events, Ending, Situation)`; Events in order, each
`action(A)`, `action(A, sensed(Outcome))`, `exog(A)` or `sys(X)` (the
start_interrupts / stop_interrupts of --vanilla).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(occurs)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/program)).
:- use_module(library(qgolog/golog/trans)).
:- use_module(library(qgolog/golog/device)).

:- multifile prolog:message//1.

%!  program_run(+Domain, +Program, +Options, -Run) is det.
%
%   Run Program (user syntax) online from Domain's initial state
%   (module documentation).  Errors of the domain or program during the
%   run end it with `error(E)`; a bad option is thrown.
%
%   @error qgolog(not_exogenous(A)) for a scripted action that is no
%   exogenous action of Domain (checked before the run).

program_run(Domain, Program, Options, Run) :-
    must_be(atom, Domain),
    must_be(list, Options),
    option(semantics(Sem), Options, main),
    option(max_steps(MaxSteps), Options, 100000),
    must_be(nonneg, MaxSteps),
    option(max_idle(MaxIdle), Options, 100000),
    must_be(positive_integer, MaxIdle),
    option(exog(Script0), Options, []),
    exog_script_valid(Domain, Script0),
    sort(1, @=<, Script0, Script),
    (   option(device(Device), Options)
    ->  Env0 = device(Device)
    ;   option(sensing(Outcomes), Options, [])
    ->  must_be(list, Outcomes),
        Env0 = outcomes(Outcomes)
    ),
    run_context(Domain, Sem, Options, Cx),
    initial_state(Domain, State0),
    initial_situation(Domain, State0, S0),
    catch(( program_internal(Domain, Program, top, P0),
            cycle(Cx, P0, S0, r(0, MaxSteps, 0-none, Script, Env0, MaxIdle), Events, Ending, S)
          ),
          error(qgolog(What), Ctx),
          ( Events = [],
            Ending = error(error(qgolog(What), Ctx)),
            S = S0
          )),
    Run = run(Events, Ending, S).

%!  run_actions(+Run, -Actions) is det.
%
%   The actions executed (and, in --vanilla, the interrupts actions) in
%   order, as they are printed.

run_actions(run(Events, _, _), Actions) :-
    convlist(event_action, Events, Actions).

event_action(action(A), A).
event_action(action(A, _), A).
event_action(sys(X), X).

%!  exog_script_valid(+Domain, +Script) is det.
%
%   Script is a list of after(N, A), N a natural number and A a ground
%   exogenous action of Domain.
%
%   @error qgolog(bad_exog_entry(E)) or qgolog(not_exogenous(A)).

exog_script_valid(Domain, Script) :-
    must_be(list, Script),
    forall(member(E, Script), exog_entry_valid(Domain, E)).

exog_entry_valid(Domain, E) :-
    (   nonvar(E),
        E = after(N, A),
        integer(N), N >= 0,
        ground(A)
    ->  (   domain_exog_action(Domain, A)
        ->  true
        ;   throw(error(qgolog(not_exogenous(A)), _))
        )
    ;   throw(error(qgolog(bad_exog_entry(E)), _))
    ).

%   cycle(+Cx, +P, +S, +R, -Events, -Ending, -SF): R is r(Done, Max,
%   Idle, Script, Env, MaxIdle): actions done, the bound, transitions
%   since the last action, the exogenous actions still to come, the
%   environment, the bound of transitions without action.

%   Each cycle runs inside a catch of its own and gives its events and
%   then either continue(P1, R1) (with the situation reached) or the
%   ending; the loop goes on outside the catch, so it runs in constant
%   stack and an error keeps what earlier cycles executed.
cycle(Cx, P, S0, R0, Events, Ending, S) :-
    catch(cycle_(Cx, P, S0, R0, Events0, Next, S1),
          error(qgolog(What), Ctx),
          ( Events0 = [],
            Next = error(error(qgolog(What), Ctx)),
            S1 = S0
          )),
    append(Events0, Events1, Events),
    (   Next = continue(P1, R1)
    ->  cycle(Cx, P1, S1, R1, Events1, Ending, S)
    ;   Events1 = [],
        Ending = Next,
        S = S1
    ).

%   continue_(+P1, +S1, +R1, -Events, -Next, -S): the end of one cycle.
continue_(P1, S1, R1, [], continue(P1, R1), S1).

cycle_(Cx, P, S0, R0, Events, Ending, S) :-
    R0 = r(Done, _, _, Script0, _, _),
    due_exog(Script0, Done, Due, Script),
    setarg_r(4, R0, Script, R1),
    exog_happen(Due, Cx, S0, S1, Events, Events1),
    decide(Cx, P, S1, Decision),
    act(Decision, Cx, S1, R1, Events1, Ending, S).

decide(Cx, P, S, Decision) :-
    Cx = cx(_, Sem, _),
    (   Sem == main
    ->  (   final(Cx, P, S)
        ->  Decision = final
        ;   trans(Cx, P, S, P1, S1, Step)
        ->  Decision = step(Step, P1, S1)
        ;   Decision = stuck(P)
        )
    ;   (   trans(Cx, P, S, P1, S1, Step)
        ->  Decision = step(Step, P1, S1)
        ;   final(Cx, P, S)
        ->  Decision = final
        ;   Decision = stuck(P)
        )
    ).

act(final, _, S, _, [], final, S).
act(stuck(_), _, S, _, [], stuck, S).
act(step(Step, P1, S1), Cx, S0, R0, Events, Ending, S) :-
    step(Step, P1, S1, Cx, S0, R0, Events, Ending, S).

step(act(A), P1, S1, Cx, _, R0, Events, Ending, S) :- !,
    acts([A], P1, S1, Cx, R0, Events, Ending, S).
step(acts(As), P1, _, Cx, S0, R0, Events, Ending, S) :- !,
    %   atomic: the actions are executed one by one from S0, with their
    %   sensing outcomes
    maplist(atomic_action, As, Bs),
    acts_from(Bs, P1, S0, Cx, R0, Events, Ending, S).
step(sys(X), P1, S1, _, _, R0, [sys(X)|Events], Ending, S) :- !,
    %   the vanilla interpreter executes start_interrupts/stop_interrupts
    %   as actions: they count for the exogenous script's after(N, _)
    sys_done(R0, R1),
    continue_(P1, S1, R1, Events, Ending, S).
step(mark(abort), _, S1, _, _, _, [], aborted, S1) :- !.
step(mark(sim(A)), P1, _, Cx, S0, R0, Events, Ending, S) :- !,
    %   a simulated exogenous action is dropped when executing
    idle(mark(sim(A)), Cx, P1, S0, R0, Events, Ending, S).
step(mark(wait), P1, S1, Cx, _, R0, Events, Ending, S) :- !,
    R0 = r(_, _, _, Script0, _, _),
    next_exog(Script0, Due, Script),
    setarg_r(4, R0, Script, R1),
    exog_happen(Due, Cx, S1, S2, Events, Events1),
    idle(mark(wait), Cx, P1, S2, R1, Events1, Ending, S).
step(Step, P1, S1, Cx, _, R0, Events, Ending, S) :-
    idle(Step, Cx, P1, S1, R0, Events, Ending, S).

sys_done(R0, R) :-
    arg(1, R0, Done0),
    Done is Done0 + 1,
    setarg_r(1, R0, Done, R).

%   A transition without action: count it, so that a program that loops
%   through tests forever is stopped, naming the procedure last entered
%   since the last action (a mark(in(Call)) step: qgolog_golog_trans).
idle(Step, _, P, S0, R0, Events, Ending, S) :-
    R0 = r(_, _, Idle0-Where0, _, _, MaxIdle),
    Idle is Idle0 + 1,
    (   Step = mark(in(H))
    ->  Where1 = procedure(H)
    ;   Where1 = Where0
    ),
    (   Idle > MaxIdle
    ->  looping_procedure(Where1, P, Where),
        throw(error(qgolog(no_action_loop(Where, MaxIdle)), _))
    ;   setarg_r(3, R0, Idle-Where1, R1),
        continue_(P, S0, R1, Events, Ending, S)
    ).

looping_procedure(Where0, P, Where) :-
    (   Where0 = procedure(_)
    ->  Where = Where0
    ;   sub_call(P, H)
    ->  Where = procedure(H)
    ;   sub_term(while(_, _, proc(PI)), P)
    ->  Where = procedure(PI)
    ;   functor(P, N, A)
    ->  Where = program(N/A)
    ).

sub_call(T, H) :-
    compound(T),
    (   T = call(H0)
    ->  H = H0
    ;   arg(_, T, A),
        sub_call(A, H)
    ),
    !.

%   acts(+As, +P1, +S1, +Cx, +R0, -Events, -Ending, -S): execute the
%   actions As of one transition, then go on with P1.  S1 is the
%   situation projected by the transition, for one action; the actions
%   of an atomic/1 are projected one by one, each after the outcome of
%   the one before.
acts([A], P1, S1, Cx, R0, Events, Ending, S) :- !,
    act_one(A, S1, Cx, R0, R, Events, Events1, Status, S2),
    (   Status == ok
    ->  continue_(P1, S2, R, Events1, Ending, S)
    ;   Events1 = [],
        Ending = Status,
        S = S2
    ).
acts_from([], P1, S0, _, R0, Events, Ending, S) :-
    continue_(P1, S0, R0, Events, Ending, S).
acts_from([A|As], P1, S0, Cx, R0, Events, Ending, S) :-
    projected(Cx, A, S0, SA),
    act_one(A, SA, Cx, R0, R, Events, Events1, Status, S2),
    (   Status == ok
    ->  acts_from(As, P1, S2, Cx, R, Events1, Ending, S)
    ;   Events1 = [],
        Ending = Status,
        S = S2
    ).

atomic_action(A, B) :-
    (   ( A == start_interrupts ; A == stop_interrupts )
    ->  B = sys(A)
    ;   B = A
    ).

projected(_, sys(start_interrupts), sit(State, _), sit(State, true)) :- !.
projected(_, sys(stop_interrupts), sit(State, _), sit(State, false)) :- !.
projected(Cx, A, sit(State0, I), sit(State, I)) :-
    context_domain(Cx, D),
    state_after(D, A, State0, State).

%   act_one(+A, +SA, +Cx, +R0, -R, -Events, ?Tail, -Status, -S): execute
%   A, whose projected situation is SA; Status is ok or the ending.
act_one(A, SA, Cx, R0, R, Events, Tail, Status, S) :-
    R0 = r(Done0, Max, _, Script, Env0, MI),
    (   Done0 >= Max
    ->  Events = Tail,
        Status = bound(max_steps(Max)),
        S = SA,
        R = R0
    ;   A = sys(X)
    ->  Events = [sys(X)|Tail],
        Status = ok,
        S = SA,
        sys_done(R0, R)
    ;   context_domain(Cx, D),
        execute(Env0, D, A, Outcome, Exogs, Env),
        sensed(Outcome, D, A, SA, S2, Event),
        Done is Done0 + 1,
        Events = [Event|Events1],
        exog_happen(Exogs, Cx, S2, S, Events1, Tail),
        Status = ok,
        R = r(Done, Max, 0-none, Script, Env, MI)
    ).

%   execute(+Env0, +D, +A, -Outcome, -Exogs, -Env): the environment does A.
execute(outcomes(Os0), D, A, Outcome, [], outcomes(Os)) :-
    (   domain_sensing_action(D, A)
    ->  (   Os0 = [O|Os]
        ->  Outcome = sensed(O)
        ;   throw(error(qgolog(missing_sensing_outcome(A)), _))
        )
    ;   Outcome = none,
        Os = Os0
    ).
execute(device(Dev), D, A, Outcome, Exogs, device(Dev)) :-
    format(string(AS), "~q", [A]),
    (   domain_sensing_action(D, A)
    ->  Sensing = true
    ;   Sensing = false
    ),
    device_request(Dev, _{do:execute, action:AS, sensing:Sensing}, Reply),
    (   Reply = ok(Dict)
    ->  true
    ;   Reply = fault(Why),
        throw(error(qgolog(device_fault(A, Why)), _))
    ),
    (   Sensing == true
    ->  (   get_dict(outcome, Dict, OText),
            text_term(OText, O)
        ->  Outcome = sensed(O)
        ;   throw(error(qgolog(missing_sensing_outcome(A)), _))
        )
    ;   Outcome = none
    ),
    (   get_dict(exog, Dict, ETexts)
    ->  must_be(list, ETexts),
        maplist(text_term, ETexts, Exogs),
        forall(member(E, Exogs), exog_entry_valid(D, after(0, E)))
    ;   Exogs = []
    ).

text_term(Text, T) :-
    (   catch(term_string(T, Text), error(syntax_error(_), _), fail),
        ground(T)
    ->  true
    ;   throw(error(qgolog(bad_device_term(Text)), _))
    ).

sensed(none, _, A, S, S, action(A)).
sensed(sensed(O), D, A, sit(State1, I), sit(State, I), action(A, sensed(O))) :-
    must_be(ground, O),
    sensed_state(D, A, O, State1, State).

%   The outcome applied as IndiGolog does: senses/2 and senses/5.
sensed_state(D, A, O, State1, State) :-
    state_sensed(D, A, O, State1, State).

%   Exogenous actions: what is due after Done actions; they happen in
%   order, each changing the state by its effects.
due_exog([after(N, A)|Es], Done, [A|Due], Rest) :-
    N =< Done,
    !,
    due_exog(Es, Done, Due, Rest).
due_exog(Es, _, [], Es).

next_exog([], [], []).
next_exog([after(N, A)|Es], [A|Due], Rest) :-
    due_exog(Es, N, Due, Rest).

exog_happen([], _, S, S, Events, Events).
exog_happen([A|As], Cx, sit(State0, I), S, [exog(A)|Events0], Events) :-
    context_domain(Cx, D),
    catch(state_after(D, A, State0, State1),
          error(qgolog(undeclared_action(_)), _),
          State1 = State0),
    exog_happen(As, Cx, sit(State1, I), S, Events0, Events).

setarg_r(I, R0, V, R) :-
    R0 =.. [r|Args0],
    nth1(I, Args0, _, Rest),
    nth1(I, Args, V, Rest),
    R =.. [r|Args].

prolog:message(error(qgolog(missing_sensing_outcome(A)), _)) -->
    [ 'The sensing action ~q needs an outcome, and none is left (give them with --sensing FILE, one per line, in order).'-[A] ].
prolog:message(error(qgolog(not_exogenous(A)), _)) -->
    [ '~q is not an exogenous action of the domain (declare it with exog_action/1).'-[A] ].
prolog:message(error(qgolog(bad_exog_entry(E)), _)) -->
    [ '~q is not an exogenous event: write after(N, Action), N the number of actions done before it.'-[E] ].
prolog:message(error(qgolog(no_action_loop(procedure(H), N)), _)) -->
    [ 'The program made ~D transitions in a row without an action, in procedure ~p: it loops without acting.'-[N, H] ].
prolog:message(error(qgolog(no_action_loop(program(PI), N)), _)) -->
    [ 'The program made ~D transitions in a row without an action (its remaining program is a ~w): it loops without acting.'-[N, PI] ].
prolog:message(error(qgolog(device_fault(A, Why)), _)) -->
    [ 'The device failed while executing ~q: ~p.'-[A, Why] ].
prolog:message(error(qgolog(bad_device_term(T)), _)) -->
    [ 'The device sent ~q, which is no ground Prolog term.'-[T] ].
