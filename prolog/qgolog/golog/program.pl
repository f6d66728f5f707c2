:- module(qgolog_golog_program,
          [ program_internal/4          % +Domain, +Program, +Context, -Internal
          ]).

/** <module> Golog programs: syntax check and internal form

The user writes programs in IndiGolog syntax (the paper, figs 5-9):

    [P1, P2, ...]       sequence ([] and no_op are the empty program)
    ?(C)                test a condition
    ndet(P1, P2)        nondeterministic choice
    pi(V, P)            choose a value for the Prolog variable V (or list)
    star(P)             repeat P zero or more times
    if(C, P1, P2)       if(C, P) is if(C, P, [])
    while(C, P)
    search(P)           offline lookahead: commit to the first shortest
                        execution of P
    Action              a primitive action (unbound arguments range over
                        the domain's actions)
    Call                a procedure declared by proc(Call, Body)
    Var                 a variable: any primitive action (pi(A, A))

program_internal/4 checks a program against its domain and gives the form
the interpreter (qgolog_golog_trans) works on, so the interpreter chooses clauses
by the main functor only:

    [] | [I|Is] | act(A) | test(C) | ndet(I1, I2) | pi(V, I) | star(I)
    | if(C, I1, I2) | while(C, I) | call(Head) | search(I)

Variables are kept: the V of pi(V, P) is the same Prolog variable in the
internal form, and the interpreter renames it each time the pi is entered.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/golog/eval)).

:- multifile prolog:message//1.

%!  program_internal(+Domain, +Program, +Context, -Internal) is det.
%
%   Internal is the internal form of Program.  Context is `top` or
%   `proc(Name/Arity)`, the procedure whose body Program is (for errors).
%
%   @error qgolog(unknown_construct(T)) for a term that is no program,
%   qgolog(missing_procedure(PI, Context)) for a call of an unknown
%   procedure or action, or an error of qgolog_golog_eval:condition_check/2.

program_internal(Domain, Program, Context, Internal) :-
    must_be(atom, Domain),
    internal(Program, Domain, Context, Internal).

internal(P, _, _, act(P)) :-
    var(P),
    !.
internal([], _, _, []) :- !.
internal([P|Ps], M, Cx, [I|Is]) :- !,
    internal(P, M, Cx, I),
    internal(Ps, M, Cx, Is).
internal(no_op, _, _, []) :- !.
internal(?(C), M, _, test(C)) :- !,
    condition_check(M, C).
internal(ndet(P1, P2), M, Cx, ndet(I1, I2)) :- !,
    internal(P1, M, Cx, I1),
    internal(P2, M, Cx, I2).
internal(pi(V, P), M, Cx, pi(V, I)) :- !,
    (   pi_variables(V)
    ->  internal(P, M, Cx, I)
    ;   throw(error(qgolog(bad_pi_variable(pi(V, P))), _))
    ).
internal(star(P), M, Cx, star(I)) :- !,
    internal(P, M, Cx, I).
internal(if(C, P1, P2), M, Cx, if(C, I1, I2)) :- !,
    condition_check(M, C),
    internal(P1, M, Cx, I1),
    internal(P2, M, Cx, I2).
internal(if(C, P1), M, Cx, I) :- !,
    internal(if(C, P1, []), M, Cx, I).
internal(while(C, P), M, Cx, while(C, I)) :- !,
    condition_check(M, C),
    internal(P, M, Cx, I).
internal(search(P), M, Cx, search(I)) :- !,
    internal(P, M, Cx, I).
internal(P, M, _, act(P)) :-
    callable(P),
    functor(P, N, A),
    M:'$golog_action_functor'(N, A),
    !.
internal(P, M, _, call(P)) :-
    callable(P),
    functor(P, N, A),
    M:'$golog_proc_functor'(N, A),
    !.
internal(P, _, _, _) :-
    callable(P),
    functor(P, N, _),
    construct_name(N),
    !,
    throw(error(qgolog(unknown_construct(P)), _)).
internal(P, _, Cx, _) :-
    callable(P),
    !,
    functor(P, N, A),
    throw(error(qgolog(missing_procedure(N/A, Cx)), _)).
internal(P, _, _, _) :-
    throw(error(qgolog(unknown_construct(P)), _)).

pi_variables(V) :-
    var(V),
    !.
pi_variables(Vs) :-
    is_list(Vs),
    maplist(var, Vs).

construct_name(?).
construct_name(ndet).
construct_name(pi).
construct_name(star).
construct_name(if).
construct_name(while).
construct_name(search).
construct_name(no_op).
construct_name('[|]').

prolog:message(error(qgolog(unknown_construct(P)), _)) -->
    [ '~p is not a program construct (expected a list, ?/1, ndet/2, pi/2, star/1, if/3, while/2, search/1, an action or a procedure call).'-[P] ].
prolog:message(error(qgolog(missing_procedure(PI, top)), _)) -->
    [ '~q is neither a primitive action, a procedure nor a program construct of the domain.'-[PI] ].
prolog:message(error(qgolog(missing_procedure(PI, proc(Proc))), _)) -->
    [ 'Procedure ~q calls ~q, which is neither a procedure, a primitive action nor a program construct.'-[Proc, PI] ].
prolog:message(error(qgolog(bad_pi_variable(P)), _)) -->
    [ 'In ~p the first argument of pi/2 must be a variable or a list of variables.'-[P] ].
