:- module(qgolog_golog_program,
          [ program_internal/4,         % +Domain, +Program, +Context, -Internal
            atom_substituted/4          % +Atom, +Value, +Term0, -Term
          ]).

/** <module> Golog programs: translation, once, to an internal form

The user writes programs in IndiGolog syntax (interpreters/transfinal*.pl
of IndiGolog; the paper's figures 5-9).  program_internal/4 translates a
program once into the internal form that the interpreter
(qgolog_golog_trans) works on, so that the interpreter chooses its clauses
by the main functor only and never walks a program to substitute names:

    user program                        internal form
    []  no_op                           nil
    [E]                                 the internal form of E
    [E|L]  (L may be any program)       seq(E', L')
    ?(C)                                test(C)
    ??(C)                               ptest(C)       (a test left in a plan)
    ndet(E1,E2) wndet rndet             ndet(E1',E2') wndet(..) rndet(..)
    pi(V, E)  V a variable              pi(V, E')      V renamed on each entry
    pi(n, E)  n an atom                 pi(V, E'')     n replaced by a fresh V
    pi([V1,..], E)                      pi(Vn, .. pi(V1, E'))  (IndiGolog's order)
    pi((V,D), E)  pi(V, D, E)           pi_in(V, D, E')  V ranges over the domain D
    pi(r(V), D, E)  rpi(V, D, E) ...    rpi_in(V, D, E')  the same, in random order
    star(E)  star(E, N)                 star(E')  star(E', N)
    if(C, E1, E2)  if(C, E)             if(C, E1', E2')
    while(C, E)                         while(C, E', Context)  (for messages)
    for(V, D, E)                        for(V', D, E')
    case(A, [if(V, E), ..])             case(A, [if(V, E'), ..])
    conc pconc iconc rconc/2            same names
    rconc(L)  rrobin(L)                 rconc_list(L')  rrobin(L')
    atomic(E)                           atomic(E')
    interrupt(C, E)                     interrupt(C, E')
    interrupt(V, C, E)                  interrupt(pi(V', if(C', E'', fail)))
    prioritized_interrupts(L)           prioritized(L')
    stop_interrupts                     stop_interrupts
    gexec(C, E)                         gexec(C, E')
    goal(S, E, F, R)                    goal(S, E', F, R')
    abort(F)  abort  commit  wait       abort(F)  abort  commit  wait
    sim(A)                              sim(A)
    search(E)  search(E, M)             search(E')
    searchc(E)  searchc(E, M)           searchc(E')
    branch(F)                           branch(F)
    shortest(E)  shortest(E, N^C)       shortest(E', Bound)   (QGolog's own)
    achieve(G)                          achieve(G)
    time(E, S)  ttime(E, S)             time(E', S)  ttime(E', S)
    sync([E1, ..])                      sync([E1', ..])
    A (a primitive action)              act(A)  or  act_eval(A) when an
                                        argument may be a fluent to evaluate
    a variable                          act(V)  (any primitive action)
    P (a procedure call)                call(P)

Atom variables: `pi(n, E)`, `rpi(n, D, E)` and `for(n, D, E)` replace
every subterm of E that is the atom n by the variable, exactly as
IndiGolog's subv/4 does (so an inner pi(n, ..) or some(n, ..) of the same
name is replaced too, and then renames it again: the same meaning).

A name that is neither a construct, a primitive action (a declared
prim_action/1 of that name and arity) nor a procedure of the domain is
an error of the translation (qgolog(missing_procedure(N/A, Context)), or
qgolog(unknown_construct(T)) for a construct name of another arity).
The domain loader translates each procedure once and keeps such an
error as a note: the file loads, and the procedure raises the error
(with its file and line) only when it is run.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/eval)).

:- multifile prolog:message//1.

%!  program_internal(+Domain, +Program, +Context, -Internal) is det.
%
%   Internal is the internal form of Program (module documentation).
%   Context is `top` or `proc(Name/Arity)`, the procedure whose body
%   Program is (named in errors).
%
%   @error qgolog(missing_procedure(N/A, Context)) for a name that is no
%   action, procedure or construct; qgolog(unknown_construct(T)) for a
%   construct name of another arity;
%   qgolog(bad_pi_variable(P)) for a pi/rpi/for whose variable is
%   neither a variable, an atom nor a list of them;
%   qgolog(bad_construct(T)) for a construct with a malformed argument
%   (e.g. case/2 whose branches are no list of if/2); or an error of
%   qgolog_golog_eval:condition_check/2 for a malformed condition.

program_internal(Domain, Program, Context, Internal) :-
    must_be(atom, Domain),
    internal(Program, Domain, Context, Internal).

%!  atom_substituted(+Atom, +Value, +Term0, -Term) is det.
%
%   Term is Term0 with every subterm that is == Atom replaced by Value
%   (IndiGolog's subv/4; variables of Term0 are kept).

atom_substituted(X, V, T0, T) :-
    (   T0 == X
    ->  T = V
    ;   compound(T0)
    ->  compound_name_arguments(T0, N, As0),
        maplist(atom_substituted(X, V), As0, As),
        compound_name_arguments(T, N, As)
    ;   T = T0
    ).

                 /*******************************
                 *          TRANSLATION         *
                 *******************************/

internal(P, _, _, act(P)) :-
    var(P),
    !.
internal([], _, _, nil) :- !.
internal([P], M, Cx, I) :- !,
    internal(P, M, Cx, I).
internal([P|Ps], M, Cx, seq(I, Is)) :- !,
    internal(P, M, Cx, I),
    internal(Ps, M, Cx, Is).
internal(P, M, Cx, I) :-
    callable(P),
    functor(P, N, A),
    construct(N, A),
    !,
    construct_internal(P, M, Cx, I).
internal(P, M, Cx, I) :-
    callable(P),
    !,
    functor(P, N, A),
    functor(T, N, A),
    (   action_name(M, P, T)
    ->  action_internal(P, I)
    ;   \+ \+ domain_procedure(M, T, _)
    ->  I = call(P)
    ;   construct(N, _)
    ->  throw(error(qgolog(unknown_construct(P)), _))
    ;   throw(error(qgolog(missing_procedure(N/A, Cx)), _))
    ).
internal(P, _, _, _) :-
    throw(error(qgolog(bad_construct(P)), _)).

%   P names a primitive action: an instance of a declaration (P itself, or
%   any action of its name and arity), or a declaration of that name and
%   arity whose instances stay open (prim_action(say(_)): the loader's
%   table of action names).
action_name(M, P, T) :-
    (   \+ \+ domain_action(M, P)
    ->  true
    ;   \+ \+ domain_action(M, T)
    ->  true
    ;   functor(T, N, A),
        current_predicate(M:'$golog_action_functor'/2),
        M:'$golog_action_functor'(N, A)
    ).

%   An action whose arguments are all variables or numbers needs no
%   evaluation of fluents in its arguments (IndiGolog's calc_arg/3).
action_internal(P, I) :-
    P =.. [_|Args],
    (   maplist(plain_argument, Args)
    ->  I = act(P)
    ;   I = act_eval(P)
    ).

plain_argument(A) :-
    (   var(A)
    ->  true
    ;   number(A)
    ).

construct(no_op, 0).
construct(?, 1).
construct(??, 1).
construct(ndet, 2).
construct(wndet, 2).
construct(rndet, 2).
construct(pi, 2).
construct(pi, 3).
construct(rpi, 2).
construct(rpi, 3).
construct(star, 1).
construct(star, 2).
construct(if, 2).
construct(if, 3).
construct(while, 2).
construct(for, 3).
construct(case, 2).
construct(conc, 2).
construct(pconc, 2).
construct(iconc, 1).
construct(rconc, 1).
construct(rconc, 2).
construct(rrobin, 1).
construct(atomic, 1).
construct(interrupt, 2).
construct(interrupt, 3).
construct(prioritized_interrupts, 1).
construct(stop_interrupts, 0).
construct(gexec, 2).
construct(goal, 4).
construct(abort, 0).
construct(abort, 1).
construct(commit, 0).
construct(wait, 0).
construct(sim, 1).
construct(search, 1).
construct(search, 2).
construct(searchc, 1).
construct(searchc, 2).
construct(branch, 1).
construct(shortest, 1).
construct(shortest, 2).
construct(achieve, 1).
construct(time, 2).
construct(ttime, 2).
construct(sync, 1).

construct_internal(no_op, _, _, nil).
construct_internal(?(C), M, _, test(C)) :-
    condition_check(M, C).
construct_internal(??(C), M, _, ptest(C)) :-
    condition_check(M, C).
construct_internal(ndet(P1, P2), M, Cx, ndet(I1, I2)) :-
    internal2(P1, P2, M, Cx, I1, I2).
construct_internal(wndet(P1, P2), M, Cx, wndet(I1, I2)) :-
    internal2(P1, P2, M, Cx, I1, I2).
construct_internal(rndet(P1, P2), M, Cx, rndet(I1, I2)) :-
    internal2(P1, P2, M, Cx, I1, I2).
construct_internal(pi(V, P), M, Cx, I) :-
    pi_internal(V, P, M, Cx, I).
construct_internal(pi(V, D, P), M, Cx, I) :-
    pi_domain_internal(V, D, P, M, Cx, I).
construct_internal(rpi(V, P), M, Cx, I) :-
    rpi_internal(V, P, M, Cx, I).
construct_internal(rpi(V, D, P), M, Cx, I) :-
    pi_domain_internal(r(V), D, P, M, Cx, I).
construct_internal(star(P), M, Cx, star(I)) :-
    internal(P, M, Cx, I).
construct_internal(star(P, N), M, Cx, star(I, N)) :-
    must_be(positive_integer, N),
    internal(P, M, Cx, I).
construct_internal(if(C, P1), M, Cx, I) :-
    construct_internal(if(C, P1, []), M, Cx, I).
construct_internal(if(C, P1, P2), M, Cx, if(C, I1, I2)) :-
    condition_check(M, C),
    internal2(P1, P2, M, Cx, I1, I2).
construct_internal(while(C, P), M, Cx, while(C, I, Cx)) :-
    condition_check(M, C),
    internal(P, M, Cx, I).
construct_internal(for(V, D, P), M, Cx, for(X, D, I)) :-
    local_variable(V, for(V, D, P), P, X, P1),
    internal(P1, M, Cx, I).
construct_internal(case(A, Bs), M, Cx, case(A, Is)) :-
    (   is_list(Bs),
        maplist(case_branch(M, Cx), Bs, Is)
    ->  true
    ;   throw(error(qgolog(bad_construct(case(A, Bs))), _))
    ).
construct_internal(conc(P1, P2), M, Cx, conc(I1, I2)) :-
    internal2(P1, P2, M, Cx, I1, I2).
construct_internal(pconc(P1, P2), M, Cx, pconc(I1, I2)) :-
    internal2(P1, P2, M, Cx, I1, I2).
construct_internal(iconc(P), M, Cx, iconc(I)) :-
    internal(P, M, Cx, I).
construct_internal(rconc(P1, P2), M, Cx, rconc(I1, I2)) :-
    internal2(P1, P2, M, Cx, I1, I2).
construct_internal(rconc(Ps), M, Cx, rconc_list(Is)) :-
    program_list(Ps, rconc(Ps), M, Cx, Is).
construct_internal(rrobin(Ps), M, Cx, rrobin(Is)) :-
    program_list(Ps, rrobin(Ps), M, Cx, Is).
construct_internal(atomic(P), M, Cx, atomic(I)) :-
    internal(P, M, Cx, I).
construct_internal(interrupt(C, P), M, Cx, interrupt(if(C, I, fail))) :-
    condition_check(M, C),
    internal(P, M, Cx, I).
construct_internal(interrupt(V, C, P), M, Cx, interrupt(I)) :-
    internal(pi(V, if(C, P, ?(neg(true)))), M, Cx, I).
construct_internal(prioritized_interrupts(Ps), M, Cx, prioritized(Is)) :-
    program_list(Ps, prioritized_interrupts(Ps), M, Cx, Is).
construct_internal(stop_interrupts, _, _, stop_interrupts).
construct_internal(gexec(C, P), M, Cx, gexec(C, I)) :-
    condition_check(M, C),
    internal(P, M, Cx, I).
construct_internal(goal(S, P, F, R), M, Cx, goal(S, I, F, IR)) :-
    condition_check(M, S),
    condition_check(M, F),
    internal2(P, R, M, Cx, I, IR).
construct_internal(abort, _, _, abort).
construct_internal(abort(F), _, _, abort(F)).
construct_internal(commit, _, _, commit).
construct_internal(wait, _, _, wait).
construct_internal(sim(A), _, _, sim(A)).
construct_internal(search(P), M, Cx, search(I)) :-
    internal(P, M, Cx, I).
construct_internal(search(P, _Message), M, Cx, search(I)) :-
    internal(P, M, Cx, I).
construct_internal(searchc(P), M, Cx, searchc(I)) :-
    internal(P, M, Cx, I).
construct_internal(searchc(P, _Message), M, Cx, searchc(I)) :-
    internal(P, M, Cx, I).
construct_internal(branch(F), _, _, branch(F)).
construct_internal(shortest(P), M, Cx, shortest(I, none)) :-
    internal(P, M, Cx, I).
construct_internal(shortest(P, B), M, Cx, shortest(I, bound(N, C))) :-
    (   nonvar(B),
        B = N^C,
        var(N)
    ->  condition_check(M, C)
    ;   throw(error(qgolog(bad_construct(shortest(P, B))), _))
    ),
    internal(P, M, Cx, I).
construct_internal(achieve(G), _, _, achieve(G)).
construct_internal(time(P, S), M, Cx, time(I, S)) :-
    must_be(nonneg, S),
    internal(P, M, Cx, I).
construct_internal(ttime(P, S), M, Cx, ttime(I, S)) :-
    must_be(nonneg, S),
    internal(P, M, Cx, I).
construct_internal(sync(Ps), M, Cx, sync(Is)) :-
    program_list(Ps, sync(Ps), M, Cx, Is).

internal2(P1, P2, M, Cx, I1, I2) :-
    internal(P1, M, Cx, I1),
    internal(P2, M, Cx, I2).

program_list(Ps, T, M, Cx, Is) :-
    (   is_list(Ps)
    ->  maplist(internal_in(M, Cx), Ps, Is)
    ;   throw(error(qgolog(bad_construct(T)), _))
    ).

internal_in(M, Cx, P, I) :-
    internal(P, M, Cx, I).

case_branch(M, Cx, if(V, P), if(V, I)) :-
    internal(P, M, Cx, I).

%   pi(V, P): V a variable, an atom (IndiGolog's atom variable), a list
%   of them (pi([V|L], E) is pi(L, pi(V, E))) or (V, D) with a domain.
pi_internal(V, P, M, Cx, I) :-
    (   var(V)
    ->  I = pi(V, I1),
        internal(P, M, Cx, I1)
    ;   V == []
    ->  internal(P, M, Cx, I)
    ;   V = [V1|Vs]
    ->  pi_internal(Vs, pi(V1, P), M, Cx, I)
    ;   V = (V1, D)
    ->  pi_domain_internal(V1, D, P, M, Cx, I)
    ;   atom(V)
    ->  atom_substituted(V, X, P, P1),
        I = pi(X, I1),
        internal(P1, M, Cx, I1)
    ;   throw(error(qgolog(bad_pi_variable(pi(V, P))), _))
    ).

rpi_internal(V, P, M, Cx, I) :-
    (   V == []
    ->  internal(P, M, Cx, I)
    ;   nonvar(V), V = [V1|Vs]
    ->  rpi_internal(Vs, rpi(V1, P), M, Cx, I)
    ;   nonvar(V), V = (V1, D)
    ->  pi_domain_internal(r(V1), D, P, M, Cx, I)
    ;   throw(error(qgolog(bad_pi_variable(rpi(V, P))), _))
    ).

pi_domain_internal(V0, D, P, M, Cx, I) :-
    (   nonvar(V0), V0 = r(V)
    ->  Kind = rpi_in
    ;   V = V0,
        Kind = pi_in
    ),
    local_variable(V, pi(V0, D, P), P, X, P1),
    internal(P1, M, Cx, I1),
    I =.. [Kind, X, D, I1].

%   local_variable(+V, +Whole, +P, -X, -P1): X is the variable that V
%   stands for in P1 (V itself, or a fresh variable replacing atom V).
local_variable(V, Whole, P, X, P1) :-
    (   var(V)
    ->  X = V,
        P1 = P
    ;   atom(V)
    ->  atom_substituted(V, X, P, P1)
    ;   throw(error(qgolog(bad_pi_variable(Whole)), _))
    ).

prolog:message(error(qgolog(unknown_construct(P)), _)) -->
    [ '~p is not a program construct (a construct name of another arity: see docs/ENGINE.md, Programs).'-[P] ].
prolog:message(error(qgolog(bad_construct(P)), _)) -->
    [ '~p is not a well-formed program construct.'-[P] ].
prolog:message(error(qgolog(missing_procedure(PI, top)), _)) -->
    [ '~q is neither a primitive action, a procedure nor a program construct of the domain.'-[PI] ].
prolog:message(error(qgolog(missing_procedure(PI, proc(Proc))), _)) -->
    [ 'Procedure ~q calls ~q, which is neither a procedure, a primitive action nor a program construct.'-[Proc, PI] ].
prolog:message(error(qgolog(bad_pi_variable(P)), _)) -->
    [ 'In ~p the variable must be a Prolog variable, an atom or a list of them.'-[P] ].
