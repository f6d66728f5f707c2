:- module(qgolog_golog_trans,
          [ trans/5,                    % +Domain, +Program, +Values, -Action, -Program1
            final/3                     % +Domain, +Program, +Values
          ]).

/** <module> Transition semantics of internal Golog programs

trans/5 and final/3 give the single-step semantics of the internal
programs of qgolog_golog_program:program_internal/4 over a state's value vector.

A step is always a primitive action: a test `?(C)` takes no step of its
own but is folded into the step (or the final check) that follows it, as
in a sequence `[?(C), A]`.  So executions are sequences of actions, and
the search counts depth in actions.

`pi(V, P)` renames V each time it is entered, so `while(C, pi(X, a(X)))`
picks a fresh X on every round.  `search(P)` finds the first shortest
execution of P from the current state (qgolog_golog_search) and commits to it.
*/

:- use_module(library(lists)).
:- use_module(library(qgolog/golog/eval)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/search), []).

:- multifile prolog:message//1.

%!  trans(+Domain, +Program, +Values, -Action, -Program1) is nondet.
%
%   Program can do the ground, possible Action for the value vector
%   Values, leaving Program1.  Solutions come in program order.
%
%   @error qgolog(unfolding_loop(Call)) if procedure calls unfold more
%   than 10000 times without an action (a recursion that never acts).

trans(M, P, Vals, A, Q) :-
    trans_(P, M, Vals, A, Q, 0).

%!  final(+Domain, +Program, +Values) is nondet.
%
%   Program may end here, for the value vector Values.

final(M, P, Vals) :-
    final_(P, M, Vals, 0).

%   trans_/6 and final_/4 take the program first, so clauses are chosen by
%   its main functor; U counts procedure unfoldings since the last action.

trans_([P|R], M, Vals, A, Q, U) :-
    (   trans_(P, M, Vals, A, P1, U),
        seq(P1, R, Q)
    ;   final_(P, M, Vals, U),
        trans_(R, M, Vals, A, Q, U)
    ).
trans_(act(A), M, Vals, A, [], _) :-
    action_id(M, A, Id),
    values_possible(M, Id, Vals).
trans_(ndet(P1, P2), M, Vals, A, Q, U) :-
    (   trans_(P1, M, Vals, A, Q, U)
    ;   trans_(P2, M, Vals, A, Q, U)
    ).
trans_(pi(V, P), M, Vals, A, Q, U) :-
    rename_local(V, P, P1),
    trans_(P1, M, Vals, A, Q, U).
trans_(star(P), M, Vals, A, Q, U) :-
    trans_(P, M, Vals, A, P1, U),
    seq(P1, [star(P)], Q).
trans_(if(C, P1, P2), M, Vals, A, Q, U) :-
    (   holds_values(M, C, Vals)
    ->  trans_(P1, M, Vals, A, Q, U)
    ;   trans_(P2, M, Vals, A, Q, U)
    ).
trans_(while(C, P), M, Vals, A, Q, U) :-
    holds_values(M, C, Vals),
    trans_(P, M, Vals, A, P1, U),
    seq(P1, [while(C, P)], Q).
trans_(call(H), M, Vals, A, Q, U) :-
    unfold(H, U, U1),
    M:'$golog_proc'(H, B),
    trans_(B, M, Vals, A, Q, U1).
trans_(search(P), M, Vals, A, Q, _) :-
    qgolog_golog_search:first_execution(M, P, Vals, [A|As]),
    findall(act(X), member(X, As), Q).

final_([], _, _, _).
final_([P|R], M, Vals, U) :-
    final_(P, M, Vals, U),
    final_(R, M, Vals, U).
final_(test(C), M, Vals, _) :-
    holds_values(M, C, Vals).
final_(ndet(P1, P2), M, Vals, U) :-
    (   final_(P1, M, Vals, U)
    ;   final_(P2, M, Vals, U)
    ).
final_(pi(V, P), M, Vals, U) :-
    rename_local(V, P, P1),
    final_(P1, M, Vals, U).
final_(star(_), _, _, _).
final_(if(C, P1, P2), M, Vals, U) :-
    (   holds_values(M, C, Vals)
    ->  final_(P1, M, Vals, U)
    ;   final_(P2, M, Vals, U)
    ).
final_(while(C, P), M, Vals, U) :-
    (   \+ holds_values(M, C, Vals)
    ->  true
    ;   final_(P, M, Vals, U)
    ).
final_(call(H), M, Vals, U) :-
    unfold(H, U, U1),
    M:'$golog_proc'(H, B),
    final_(B, M, Vals, U1).
final_(search(P), M, Vals, U) :-
    final_(P, M, Vals, U).
final_(act(_), _, _, _) :-
    fail.

unfold(H, U, U1) :-
    U1 is U + 1,
    (   U1 > 10000
    ->  throw(error(qgolog(unfolding_loop(H)), _))
    ;   true
    ).

%   seq(+P, +Rest, -Q): the sequence P then Rest, flattened.

seq([], R, Q) :- !,
    Q = R.
seq([P|Ps], R, Q) :- !,
    append([P|Ps], R, Q).
seq(P, R, [P|R]).

prolog:message(error(qgolog(unfolding_loop(H)), _)) -->
    [ 'The procedure call ~p unfolds forever without doing an action.'-[H] ].
