:- module(qgolog_golog_trans,
          [ run_context/4,              % +Domain, +Semantics, +Options, -Context
            context_domain/2,           % +Context, -Domain
            initial_situation/3,        % +Domain, +State, -Situation
            situation_state/2,          % +Situation, -State
            trans/6,                    % +Context, +Program, +Sit, -Program1, -Sit1, -Step
            final/3,                    % +Context, +Program, +Sit
            action_steps/4,             % +Context, +Program, +Sit, -Steps
            final_closure/3,            % +Context, +Program, +Sit
            program_situation_key/3,    % +Program, +Sit, -Key
            steps_actions/2,            % +Steps, -Actions
            count_node/3                % +Context, +Counter, +Construct
          ]).

/** <module> Transition semantics of internal Golog programs

trans/6 and final/3 are IndiGolog's trans/4 and final/2
(interpreters/transfinal*.pl) over the internal programs of
qgolog_golog_program.  A configuration is a program and a *situation*
`sit(State, Interrupts)`: the golog state (qgolog_golog_state) and
whether interrupts are running (IndiGolog's global `interrupts_running`
flag, here passed explicitly).

A transition has a Step, the label of what it did:

    tau               nothing outside (a test, a choice, entering a pi ...)
    act(A)            the primitive action A (Sit1 is projected: state_after/4)
    acts([A1, ..])    atomic(E): the actions of one whole execution of E
    sys(start_interrupts) sys(stop_interrupts)
                      the --vanilla interpreter's own actions (printed)
    mark(M)           a meta step: stop_interrupts, commit, wait, abort,
                      sim(A), branch(F), test(C), or in(Call): a tau step
                      that entered the procedure Call

A test `?(C)` is a transition of its own (Step tau), as in IndiGolog:
so `[?(C)]` is not final, and a program ending in a test must take that
step.

The semantics is the main interpreter's (`main`: IndiGolog's
interpreters/indigolog.pl with transfinal.pl), the plain one's
(`vanilla`: indigolog_plain.pl) or QGolog's offline search's (`offline`:
vanilla's order of sequences, stars and procedures, main's interrupts;
used by search_program/4 and shortest/1,2).  Main and vanilla differ in
the order of solutions and in interrupts:

  - sequence [E|L]: main first skips a final E, then steps in E;
    vanilla steps in E first.
  - star(E): main first does E once and leaves the star (then E, then
    star again); vanilla only does E, then star again.
  - procedures: main takes the first body of proc/2, vanilla all.
  - interrupts: main keeps a flag set by prioritized_interrupts and
    cleared by stop_interrupts (not an action); vanilla does the
    actions start_interrupts and stop_interrupts (printed).

Procedure bodies are the loader's translations (or, for a domain without
them, translated on their first call and cached per head and body); a
call that unfolds more than 10,000 times within one transition is
stopped (qgolog(unfolding_loop(Call))).  The search constructs search/1 and
searchc/1 are in qgolog_golog_lookahead; shortest/1,2 is in
qgolog_golog_search.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(random)).
:- use_module(library(time)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/eval)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/program)).
:- use_module(library(qgolog/golog/search), []).
:- use_module(library(qgolog/golog/lookahead)).

:- multifile prolog:message//1.

%!  run_context(+Domain, +Semantics, +Options, -Context) is det.
%
%   Context of a run of Domain with Semantics `main`, `vanilla` or
%   `offline` (QGolog's offline search: sequences and stars in vanilla's
%   order, every procedure body, interrupts as in main).
%   Options: max_nodes(N), the most configurations one search/1,
%   searchc/1 or shortest/1 may visit (default 1,000,000).

run_context(Domain, Semantics, Options, cx(Domain, Semantics, Limits)) :-
    must_be(atom, Domain),
    must_be(oneof([main, vanilla, offline]), Semantics),
    must_be(list, Options),
    option(max_nodes(MaxNodes), Options, 1000000),
    must_be(positive_integer, MaxNodes),
    Limits = limits(MaxNodes, true).

%!  context_domain(+Context, -Domain) is det.

context_domain(cx(D, _, _), D).

%!  initial_situation(+Domain, +State, -Situation) is det.
%!  situation_state(+Situation, -State) is det.
%
%   A situation: State, interrupts not running.

initial_situation(_, State, sit(State, false)).

situation_state(sit(State, _), State).

%!  trans(+Context, +Program, +Sit, -Program1, -Sit1, -Step) is nondet.
%
%   One transition of the internal Program in situation Sit, in the
%   order of solutions of the context's semantics.
%
%   @error qgolog(unfolding_loop(Call)) for a procedure that unfolds
%   forever within one transition; the located error of a procedure
%   whose body names no action or procedure, when it is run;
%   qgolog(search_bound(..)) when a
%   search visits more configurations than the max_nodes limit.

trans(Cx, P, S, P1, S1, Step) :-
    t(P, Cx, S, P1, S1, Step, 0).

%!  final(+Context, +Program, +Sit) is semidet.
%
%   Program may end in Sit.

final(Cx, P, S) :-
    once(f(P, Cx, S, 0)).

%!  action_steps(+Context, +Program, +Sit, -Steps) is det.
%
%   Steps lists `Step-P1-S1`: every acting step the program can do next
%   after any tau transitions (tests, choices, meta steps other than
%   abort), with the configuration after it, in order of solutions, each
%   once.  Step is act(A), acts(As) or sys(X).  The closure is what the
%   shortest-first search expands.

action_steps(Cx, P, S, Steps) :-
    findall(A-P1-S1, closure_action(Cx, P, S, A, P1, S1), Steps).

closure_action(Cx, P, S, Step, P1, S1) :-
    closure_action_(Cx, P, S, none, 0, Step, P1, S1).

%   One pass over the transitions: tau ones are followed (each
%   configuration once on the current path, whose keys are computed only
%   once a tau step is taken), acting ones are given.
closure_action_(Cx, P, S, Path0, N, Step, P1, S1) :-
    trans(Cx, P, S, Q, T, Step0),
    (   acting_step(Step0)
    ->  Step = Step0,
        P1 = Q,
        S1 = T
    ;   tau_step(Step0),
        N < 10000,
        (   Path0 == none
        ->  program_situation_key(P, S, K0),
            Path = [K0]
        ;   Path = Path0
        ),
        program_situation_key(Q, T, K),
        \+ memberchk(K, Path),
        N1 is N + 1,
        closure_action_(Cx, Q, T, [K|Path], N1, Step, P1, S1)
    ).

acting_step(act(_)).
acting_step(acts(_)).
acting_step(sys(_)).

%!  steps_actions(+Steps:list, -Actions:list) is det.
%
%   Actions are the actions the Steps did, in order (act(A) is A,
%   acts(As) are As, sys(X) is X; other steps do none).

steps_actions(Steps, Actions) :-
    foldl(step_actions, Steps, Actions, []).

%!  final_closure(+Context, +Program, +Sit) is semidet.
%
%   Program may end in Sit after tau transitions only.

final_closure(Cx0, P, S) :-
    tau_context(Cx0, Cx),
    once(( tau_closure(Cx, P, S, Q, T),
           final(Cx0, Q, T) )).

%   The context of a closure over tau transitions only: primitive actions
%   are not tried (their effects are not computed for nothing).
tau_context(cx(D, Sem, limits(M, _)), cx(D, Sem, limits(M, false))).

acting_context(cx(D, Sem, limits(M, _)), cx(D, Sem, limits(M, true))).

%   tau_closure(+Cx, +P, +S, -Q, -T): (Q, T) is reachable from (P, S) by
%   tau transitions (tests and meta steps other than sim), depth first,
%   each configuration once on the current path.
tau_closure(Cx, P, S, Q, T) :-
    program_situation_key(P, S, K),
    tau_closure_(Cx, P, S, [K], Q, T, 0).

tau_closure_(_, P, S, _, P, S, _).
tau_closure_(Cx, P, S, Path, Q, T, N) :-
    N < 10000,
    trans(Cx, P, S, P1, S1, Step),
    tau_step(Step),
    program_situation_key(P1, S1, K),
    \+ memberchk(K, Path),
    N1 is N + 1,
    tau_closure_(Cx, P1, S1, [K|Path], Q, T, N1).

tau_step(tau).
tau_step(mark(M)) :-
    M \== abort.

%!  program_situation_key(+Program, +Sit, -Key) is det.
%
%   A ground key of the configuration, equal for programs that are
%   variants (for visited sets).

program_situation_key(P, S, K) :-
    variant_sha1(P-S, K).

                 /*******************************
                 *            TRANS             *
                 *******************************/

%   t(+Program, +Cx, +S, -Program1, -S1, -Step, +U): U counts procedure
%   unfoldings within this transition.

t(nil, _, _, _, _, _, _) :- fail.
t(fail, _, _, _, _, _, _) :- fail.
t(seq(E, L), Cx, S, P1, S1, Step, U) :-
    Cx = cx(_, Sem, _),
    seq_trans(Sem, E, L, Cx, S, P1, S1, Step, U).
t(test(C), Cx, S, nil, S, tau, _) :-
    holds_in(Cx, C, S).
t(ptest(C), Cx, S, nil, S, mark(test(C)), _) :-
    holds_in(Cx, C, S).
t(act(A), Cx, S, nil, S1, act(A), _) :-
    action_trans(Cx, A, S, S1).
t(act_eval(A0), Cx, S, nil, S1, act(A), _) :-
    Cx = cx(_, Sem, _),
    (   Sem == vanilla                  % indigolog_plain.pl executes the
    ->  A = A0                          % action as written
    ;   S = sit(State, _),
        arguments_evaluated(A0, State, A)
    ),
    action_trans(Cx, A, S, S1).
t(ndet(E1, E2), Cx, S, P1, S1, Step, U) :-
    (   t(E1, Cx, S, P1, S1, Step, U)
    ;   t(E2, Cx, S, P1, S1, Step, U)
    ).
t(wndet(E1, E2), Cx, S, P1, S1, Step, U) :-
    (   t(E1, Cx, S, Q, T, St, U)
    ->  P1 = Q, S1 = T, Step = St
    ;   t(E2, Cx, S, P1, S1, Step, U)
    ).
t(rndet(E1, E2), Cx, S, P1, S1, Step, U) :-
    (   random_between(1, 2, 1)
    ->  ( t(E1, Cx, S, P1, S1, Step, U) ; t(E2, Cx, S, P1, S1, Step, U) )
    ;   ( t(E2, Cx, S, P1, S1, Step, U) ; t(E1, Cx, S, P1, S1, Step, U) )
    ).
t(pi(V, E), Cx, S, P1, S1, Step, U) :-
    pi_entered(V, E, E1),
    t(E1, Cx, S, P1, S1, Step, U).
t(pi_in(V, D, E), Cx, S, P1, S1, Step, U) :-
    domain_list(Cx, D, S, L),
    member(W, L),
    bound_copy(V, W, E, E1),
    t(E1, Cx, S, P1, S1, Step, U).
t(rpi_in(V, D, E), Cx, S, P1, S1, Step, U) :-
    domain_list(Cx, D, S, L0),
    random_permutation(L0, L),
    member(W, L),
    bound_copy(V, W, E, E1),
    t(E1, Cx, S, P1, S1, Step, U).
t(star(E), Cx, S, P1, S1, Step, U) :-
    Cx = cx(_, Sem, _),
    t(E, Cx, S, E1, S1, Step, U),
    star_rest(Sem, E1, star(E), P1).
t(star(E, N), Cx, S, P1, S1, Step, U) :-
    t(E, Cx, S, E1, S1, Step, U),
    (   N =:= 1
    ->  P1 = E1
    ;   M is N - 1,
        seq(E1, star(E, M), P1)
    ).
t(if(C, E1, E2), Cx, S, P1, S1, Step, U) :-
    (   holds_in(Cx, C, S)
    ->  t(E1, Cx, S, P1, S1, Step, U)
    ;   t(E2, Cx, S, P1, S1, Step, U)
    ).
t(while(C, E, W), Cx, S, P1, S1, Step, U) :-
    holds_in(Cx, C, S),
    t(E, Cx, S, E1, S1, Step, U),
    seq(E1, while(C, E, W), P1).
t(for(V, D, E), Cx, S, P1, S1, Step, U) :-
    domain_list(Cx, D, S, L),
    t(for_list(V, L, E), Cx, S, P1, S1, Step, U).
t(for_list(V, [F|L], E), Cx, S, P1, S1, Step, U) :-
    bound_copy(V, F, E, E1),
    t(E1, Cx, S, Q, S1, Step, U),
    seq(Q, for_list(V, L, E), P1).
t(case(A, Bs), Cx, S, P1, S, tau, _) :-
    Bs = [if(V, E)|Rest],
    (   sensed_value(Cx, A, S, V)
    ->  P1 = E
    ;   P1 = case(A, Rest)
    ).
t(conc(E1, E2), Cx, S, P1, S1, Step, U) :-
    (   t(E1, Cx, S, Q, S1, Step, U),
        P1 = conc(Q, E2)
    ;   t(E2, Cx, S, Q, S1, Step, U),
        P1 = conc(E1, Q)
    ).
t(pconc(E1, E2), Cx, S, P1, S1, Step, U) :-
    (   t(E1, Cx, S, Q, T, St, U)
    ->  P1 = pconc(Q, E2), S1 = T, Step = St
    ;   t(E2, Cx, S, Q, S1, Step, U),
        P1 = pconc(E1, Q)
    ).
t(iconc(E), Cx, S, conc(E1, iconc(E)), S1, Step, U) :-
    t(E, Cx, S, E1, S1, Step, U).
t(rconc(E1, E2), Cx, S, rconc(Q1, Q2), S1, Step, U) :-
    (   random_between(1, 2, 1)
    ->  (   t(E1, Cx, S, Q1, S1, Step, U), Q2 = E2
        ;   t(E2, Cx, S, Q2, S1, Step, U), Q1 = E1
        )
    ;   (   t(E2, Cx, S, Q2, S1, Step, U), Q1 = E1
        ;   t(E1, Cx, S, Q1, S1, Step, U), Q2 = E2
        )
    ).
t(rconc_list(L), Cx, S, rconc_list([E1|Rest]), S1, Step, U) :-
    L \== [],
    length(L, N),
    random_between(1, N, R),
    nth1(R, L, E, Rest),
    t(E, Cx, S, E1, S1, Step, U).
t(rrobin(L), Cx, S, rrobin(L2), S1, Step, U) :-
    select(E, L, Rest),
    t(E, Cx, S, E1, S1, Step, U),
    append(Rest, [E1], L2).
t(atomic(E), Cx0, S, nil, S1, acts(As), _) :-
    acting_context(Cx0, Cx),
    first_execution(Cx, E, S, Steps, S1),
    !,
    steps_actions(Steps, As).
t(interrupt(E), Cx, S, P1, S1, Step, U) :-
    S = sit(_, true),
    t(E, Cx, S, E1, S1, Step, U),
    seq(E1, interrupt(E), P1).
t(prioritized(Is), Cx, S, P1, S1, Step, U) :-
    interrupts_chain(Is, Chain),
    Cx = cx(_, Sem, _),
    S = sit(State, _),
    (   Sem \== vanilla
    ->  t(Chain, Cx, sit(State, true), P1, S1, Step, U)
    ;   P1 = Chain,
        S1 = sit(State, true),
        Step = sys(start_interrupts)
    ).
t(stop_interrupts, Cx, sit(State, _), nil, sit(State, false), Step, _) :-
    Cx = cx(_, Sem, _),
    (   Sem \== vanilla
    ->  Step = mark(stop_interrupts)
    ;   Step = sys(stop_interrupts)
    ).
t(gexec(C, E), Cx, S, gexec(C, E1), S1, Step, U) :-
    holds_in(Cx, C, S),
    t(E, Cx, S, E1, S1, Step, U).
t(goal(PS, E, PF, ER), Cx, S, P1, S1, Step, U) :-
    \+ holds_in(Cx, PS, S),
    (   holds_in(Cx, PF, S)
    ->  t(ER, Cx, S, P1, S1, Step, U)
    ;   t(E, Cx, S, E1, S1, Step, U),
        P1 = goal(PS, E1, PF, ER)
    ).
t(abort(F), _, sit(State0, I), nil, sit(State, I), tau, _) :-
    state_update(State0, [F-false], State).
t(abort, _, S, nil, S, mark(abort), _).
t(commit, _, S, nil, S, mark(commit), _).
t(wait, _, S, nil, S, mark(wait), _).
t(sim(A0), Cx, S, nil, S1, mark(sim(A)), _) :-
    S = sit(State0, I),
    arguments_evaluated(A0, State0, A),
    context_domain(Cx, D),
    domain_exog_action(D, A),
    ground(A),
    state_after(D, A, State0, State1),
    S1 = sit(State1, I).
t(branch(F), _, S, nil, S, mark(branch(F)), _).
t(search(E), Cx0, S, P1, S1, Step, _) :-
    acting_context(Cx0, Cx),
    replan(search, E, Cx, S, P1, S1, Step).
t(followpath(Kind, E, Path), Cx0, S, P1, S1, Step, _) :-
    acting_context(Cx0, Cx),
    (   Path = [c(S0, St, E1, T1)|Rest],
        St \== final,
        S0 == S
    ->  P1 = followpath(Kind, E1, Rest),
        S1 = T1,
        Step = St
    ;   replan(Kind, E, Cx, S, P1, S1, Step)
    ).
t(searchc(E), Cx0, S, P1, S, tau, _) :-
    acting_context(Cx0, Cx),
    conditional_plan(Cx, E, S, Plan),
    context_domain(Cx, D),
    program_internal(D, Plan, top, P1).
t(shortest(E, Bound), Cx0, S, P1, S1, Step, _) :-
    acting_context(Cx0, Cx),
    replan(shortest(Bound), E, Cx, S, P1, S1, Step).
t(achieve(G), Cx, S, P1, S1, Step, U) :-
    context_domain(Cx, D),
    holds_in(Cx, rule(G, Guard, Body), S),
    program_internal(D, if(Guard, Body, ?(false)), top, I),
    t(I, Cx, S, P1, S1, Step, U).
t(time(E, Sec), Cx, S, P1, S1, Step, U) :-
    catch(call_with_time_limit(Sec, once(t(E, Cx, S, P1, S1, Step, U))),
          time_limit_exceeded, fail).
t(ttime(E, Sec), Cx, S, time(E1, Sec), S1, Step, U) :-
    t(time(E, Sec), Cx, S, E1, S1, Step, U).
t(sync(Es), Cx0, S, sync(Es1), S1, Step, _) :-
    Es = [_|_],
    acting_context(Cx0, Cx),
    sync_trans(Es, Cx, S, Step, Es1, S1).
t(call(H), Cx, S, P1, S1, Step, U) :-
    unfold(Cx, H, U, I, U1),
    t(I, Cx, S, P1, S1, Step0, U1),
    (   Step0 == tau
    ->  Step = mark(in(H))
    ;   Step = Step0
    ).

seq_trans(main, E, L, Cx, S, P1, S1, Step, U) :-
    (   once(f(E, Cx, S, U)),
        t(L, Cx, S, P1, S1, Step, U)
    ;   t(E, Cx, S, E1, S1, Step, U),
        seq(E1, L, P1)
    ).
seq_trans(Sem, E, L, Cx, S, P1, S1, Step, U) :-
    Sem \== main,
    (   t(E, Cx, S, E1, S1, Step, U),
        seq(E1, L, P1)
    ;   once(f(E, Cx, S, U)),
        t(L, Cx, S, P1, S1, Step, U)
    ).

%   main's star: E once and leave, or E then the star again.
star_rest(main, E1, _, E1).
star_rest(_, E1, Star, P1) :-
    seq(E1, Star, P1).

%   step_actions(+Step)// : the actions a step does.
step_actions(act(A)) --> !, [A].
step_actions(acts(As)) --> !, As.
step_actions(sys(X)) --> !, [X].
step_actions(_) --> [].

interrupts_chain([], stop_interrupts).
interrupts_chain([I|Is], pconc(I, Chain)) :-
    interrupts_chain(Is, Chain).

%   replan(+Kind, +E, +Cx, +S, -P1, -S1, -Step): search E from S (again,
%   when the situation is not the one the path expected) and take the
%   first step of the path found.
replan(search, E, Cx, S, P1, S1, Step) :-
    dfs_search(Cx, E, S, P1, S1, Step).
replan(shortest(Bound), E, Cx, S, followpath(shortest(Bound), E1, Rest), S1,
       Step) :-
    qgolog_golog_search:shortest_path(Cx, E, Bound, S, Path),
    Path = [c(_, Step, E1, S1)|Rest],
    Step \== final.

                 /*******************************
                 *            FINAL             *
                 *******************************/

f(nil, _, _, _).
f(seq(E, L), Cx, S, U) :-
    f(E, Cx, S, U),
    f(L, Cx, S, U).
f(ndet(E1, E2), Cx, S, U) :-
    (   f(E1, Cx, S, U)
    ;   f(E2, Cx, S, U)
    ).
f(wndet(E1, E2), Cx, S, U) :-
    f(E1, Cx, S, U),
    f(E2, Cx, S, U).
f(rndet(E1, E2), Cx, S, U) :-
    (   f(E1, Cx, S, U)
    ;   f(E2, Cx, S, U)
    ).
f(pi(V, E), Cx, S, U) :-
    pi_entered(V, E, E1),
    f(E1, Cx, S, U).
f(pi_in(V, D, E), Cx, S, U) :-
    domain_list(Cx, D, S, L),
    member(W, L),
    bound_copy(V, W, E, E1),
    f(E1, Cx, S, U),
    !.
f(rpi_in(V, D, E), Cx, S, U) :-
    f(pi_in(V, D, E), Cx, S, U).
f(star(_), _, _, _).
f(star(_, _), _, _, _).
f(if(C, E1, E2), Cx, S, U) :-
    (   holds_in(Cx, C, S)
    ->  f(E1, Cx, S, U)
    ;   f(E2, Cx, S, U)
    ).
f(while(C, E, _), Cx, S, U) :-
    (   \+ holds_in(Cx, C, S)
    ->  true
    ;   f(E, Cx, S, U)
    ).
f(for(V, D, E), Cx, S, U) :-
    domain_list(Cx, D, S, L),
    f(for_list(V, L, E), Cx, S, U).
f(for_list(_, [], _), _, _, _).
f(for_list(V, [F|L], E), Cx, S, U) :-
    bound_copy(V, F, E, E1),
    f(E1, Cx, S, U),
    f(for_list(V, L, E), Cx, S, U).
f(conc(E1, E2), Cx, S, U) :-
    f(E1, Cx, S, U),
    f(E2, Cx, S, U).
f(pconc(E1, E2), Cx, S, U) :-
    f(E1, Cx, S, U),
    f(E2, Cx, S, U).
f(iconc(_), _, _, _).
f(rconc(E1, E2), Cx, S, U) :-
    f(E1, Cx, S, U),
    f(E2, Cx, S, U).
f(rconc_list(L), Cx, S, U) :-
    forall(member(E, L), f(E, Cx, S, U)).
f(rrobin(L), Cx, S, U) :-
    forall(member(E, L), f(E, Cx, S, U)).
f(atomic(E), Cx, S, U) :-
    f(E, Cx, S, U).
f(interrupt(E), Cx, S, U) :-
    (   S = sit(_, false)
    ->  true
    ;   f(E, Cx, S, U)
    ).
f(gexec(C, E), Cx, S, U) :-
    (   \+ holds_in(Cx, C, S)
    ->  true
    ;   f(E, Cx, S, U)
    ).
f(goal(PS, E, _, _), Cx, S, U) :-
    (   holds_in(Cx, PS, S)
    ->  true
    ;   f(E, Cx, S, U)
    ).
f(search(E), Cx, S, U) :-
    f(E, Cx, S, U).
f(followpath(_, E, Path), Cx, S, U) :-
    (   Path = [c(S0, final, _, _)],
        S0 == S
    ->  true
    ;   f(E, Cx, S, U)
    ).
f(searchc(E), Cx, S, U) :-
    f(E, Cx, S, U).
f(shortest(E, _), Cx, S, _) :-
    final_closure(Cx, E, S).
f(achieve(G), Cx, S, U) :-
    context_domain(Cx, D),
    holds_in(Cx, rule(G, Guard, Body), S),
    program_internal(D, if(Guard, Body, ?(false)), top, I),
    f(I, Cx, S, U).
f(time(E, Sec), Cx, S, U) :-
    catch(call_with_time_limit(Sec, once(f(E, Cx, S, U))),
          time_limit_exceeded, fail).
f(ttime(E, Sec), Cx, S, U) :-
    f(time(E, Sec), Cx, S, U).
f(sync(Es), Cx, S, _) :-
    forall(member(E, Es), final_closure(Cx, E, S)).
f(call(H), Cx, S, U) :-
    unfold(Cx, H, U, I, U1),
    f(I, Cx, S, U1).

                 /*******************************
                 *           HELPERS            *
                 *******************************/

%   seq(+P, +Rest, -Q): P then Rest; a finished P leaves Rest.
seq(nil, R, Q) :- !,
    Q = R.
seq(P, R, seq(P, R)).

%   A condition with free variables gives its bindings one by one (a test
%   ?(f(X) = 3) after a pi, as IndiGolog's holds/2); a ground one holds
%   once, however many proofs it has.
holds_in(Cx, C, sit(State, _)) :-
    context_domain(Cx, D),
    (   ground(C)
    ->  once(holds(D, C, State))
    ;   holds(D, C, State)
    ).

%   An action: declared, ground by the domain's enumeration, possible.
action_trans(Cx, A, sit(State0, I), sit(State, I)) :-
    Cx = cx(D, _, limits(_, true)),
    action_possible(D, A, State0),
    state_after(D, A, State0, State).

%   A domain's rules that recurse without end (`p :- p`) are stopped by
%   the evaluator's bound on each call of a domain predicate
%   (qgolog_golog_eval, flag qgolog_eval_inferences), with a message
%   naming the predicate; errors of their arithmetic keep their
%   backtrace, so that the command line names the clause.

%   IndiGolog's calc_arg/3: an argument that is a fluent of the state is
%   replaced by its value (also inside compound arguments).
arguments_evaluated(A0, State, A) :-
    (   compound(A0)
    ->  compound_name_arguments(A0, N, Args0),
        maplist(argument_value(State), Args0, Args),
        compound_name_arguments(A, N, Args)
    ;   A = A0
    ).

argument_value(State, T0, T) :-
    (   var(T0)
    ->  T = T0
    ;   \+ callable(T0)
    ->  T = T0
    ;   ground(T0),
        catch(state_value(State, T0, V), error(qgolog(_), _), fail)
    ->  T = V
    ;   compound(T0)
    ->  compound_name_arguments(T0, N, As0),
        maplist(argument_value(State), As0, As),
        compound_name_arguments(T, N, As)
    ;   T = T0
    ).

%   domain_list(+Cx, +D, +S, -L): IndiGolog's getdomain/2: D is a list,
%   or the name of a sort: a static predicate D(L) of the domain.
domain_list(Cx, D, sit(State, _), L) :-
    (   is_list(D)
    ->  L = D
    ;   atom(D)
    ->  G =.. [D, L0],
        context_domain(Cx, M),
        (   holds(M, G, State),
            is_list(L0)
        ->  L = L0
        ;   throw(error(qgolog(no_sort(D)), _))
        )
    ;   throw(error(qgolog(no_sort(D)), _))
    ).

%   pi_entered(+V, +E, -E1): E with the pi's variable fresh.  When an
%   outer choice has bound V already (pi(x, [a(x), pi(x, b(x))]): the
%   inner pi's x is the outer one, bound by a(x)), IndiGolog's subv/4
%   replaces that value in E by a fresh variable: so does this.
pi_entered(V, E, E1) :-
    (   var(V)
    ->  rename_local(V, E, E1)
    ;   atom_substituted(V, _, E, E1)
    ).

%   bound_copy(+V, +W, +E, -E1): E1 is a copy of E with V bound to W and
%   the other variables shared.
bound_copy(V, W, E, E1) :-
    rename_local(V, V-E, V1-E1),
    V1 = W.

%   The last sensed value of the fluent that A senses (IndiGolog's
%   sensed/3, on the state: senses(A, F) and F's present value).
sensed_value(Cx, A, sit(State, _), V) :-
    context_domain(Cx, D),
    domain_senses(D, A, F),
    state_value(State, F, V0),
    !,
    V = V0.

unfold(cx(D, Sem, _), H, U, I, U1) :-
    U1 is U + 1,
    (   U1 > 10000
    ->  throw(error(qgolog(unfolding_loop(H)), _))
    ;   true
    ),
    (   Sem == main
    ->  once(procedure_body(D, H, I))
    ;   procedure_body(D, H, I)
    ).

%   The loader translates every procedure once (qgolog_golog_domain keeps
%   the internal bodies, and a faulty one raises its located error when
%   run); a domain without that table has its bodies translated here, on
%   their first call.
procedure_body(D, H, I) :-
    (   current_predicate(D:'$golog_proc'/2)
    ->  D:'$golog_proc'(H, I)
    ;   domain_procedure(D, H, Body),
        procedure_internal(D, H, Body, I)
    ).

%   Translation of a procedure body, once per head and body (a cache of
%   translated code in the domain module, like compiled conditions).
procedure_internal(D, H, Body, I) :-
    variant_sha1(H-Body, Key),
    (   current_predicate(D:'$golog_proc_internal'/2),
        D:'$golog_proc_internal'(Key, H1-B1-I1)
    ->  H1-B1 = H-Body,
        I = I1
    ;   functor(H, N, A),
        program_internal(D, Body, proc(N/A), I),
        copy_term(H-Body-I, Entry),
        assertz(D:'$golog_proc_internal'(Key, Entry))
    ).

%   sync: every program does the same action A after tau steps.
sync_trans([E], Cx, S, A, [E1], S1) :- !,
    closure_action(Cx, E, S, A, E1, S1).
sync_trans([E|Es], Cx, S, A, [E1|Es1], S1) :-
    closure_action(Cx, E, S, A, E1, S1),
    sync_trans(Es, Cx, S, A, Es1, _).

%!  count_node(+Context, +Counter, +Construct) is det.
%
%   One more configuration visited by a search (Counter is a term
%   count(N), updated in place, local to the search).
%
%   @error qgolog(search_bound(Construct, max_nodes(N))) past the
%   context's max_nodes.

count_node(cx(_, _, limits(Max, _)), Counter, Construct) :-
    arg(1, Counter, N0),
    N is N0 + 1,
    (   N > Max
    ->  throw(error(qgolog(search_bound(Construct, max_nodes(Max))), _))
    ;   nb_setarg(1, Counter, N)
    ).

prolog:message(error(qgolog(unfolding_loop(H)), _)) -->
    [ 'The procedure ~p unfolds forever without a transition (it calls itself before any action or test).'-[H] ].
prolog:message(error(qgolog(no_sort(D)), _)) -->
    [ '~p is neither a list nor a sort of the domain (a static predicate ~p(List)).'-[D, D] ].
prolog:message(error(qgolog(search_bound(Construct, max_nodes(N))), _)) -->
    [ 'The ~w search stopped after visiting ~D configurations (the max-nodes bound); raise it with --max-nodes.'-[Construct, N] ].
