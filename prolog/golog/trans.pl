:- module(golog_trans,
          [ trans/5,                    % +Domain, +Program, +Values, -Action, -Program1
            final/3                     % +Domain, +Program, +Values
          ]).

/** <module> Transition semantics of internal Golog programs

trans/5 and final/3 give the single-step semantics of the internal
programs of golog_program:program_internal/4 over a state's value vector.

A step is always a primitive action: a test `?(C)` takes no step of its
own but is folded into the step (or the final check) that follows it, as
in a sequence `[?(C), A]`.  So executions are sequences of actions, and
the search counts depth in actions.

`pi(V, P)` renames V each time it is entered, so `while(C, pi(X, a(X)))`
picks a fresh X on every round.  `search(P)` finds the first shortest
execution of P from the current state (golog_search) and commits to it.
*/

:- use_module(library(lists)).
:- use_module(library(golog/eval)).
:- use_module(library(golog/progress)).
:- use_module(library(golog/search), []).

%!  trans(+Domain, +Program, +Values, -Action, -Program1) is nondet.
%
%   Program can do the ground, possible Action for the value vector
%   Values, leaving Program1.  Solutions come in program order.

trans(M, [P|R], Vals, A, Q) :-
    (   trans(M, P, Vals, A, P1),
        seq(P1, R, Q)
    ;   final(M, P, Vals),
        trans(M, R, Vals, A, Q)
    ).
trans(M, act(A), Vals, A, []) :-
    action_id(M, A, Id),
    values_possible(M, Id, Vals).
trans(M, ndet(P1, P2), Vals, A, Q) :-
    (   trans(M, P1, Vals, A, Q)
    ;   trans(M, P2, Vals, A, Q)
    ).
trans(M, pi(V, P), Vals, A, Q) :-
    fresh(V, P, P1),
    trans(M, P1, Vals, A, Q).
trans(M, star(P), Vals, A, Q) :-
    trans(M, P, Vals, A, P1),
    seq(P1, [star(P)], Q).
trans(M, if(C, P1, P2), Vals, A, Q) :-
    (   holds_values(M, C, Vals)
    ->  trans(M, P1, Vals, A, Q)
    ;   trans(M, P2, Vals, A, Q)
    ).
trans(M, while(C, P), Vals, A, Q) :-
    holds_values(M, C, Vals),
    trans(M, P, Vals, A, P1),
    seq(P1, [while(C, P)], Q).
trans(M, call(H), Vals, A, Q) :-
    M:'$golog_proc'(H, B),
    trans(M, B, Vals, A, Q).
trans(M, search(P), Vals, A, Q) :-
    golog_search:first_execution(M, P, Vals, [A|As]),
    findall(act(X), member(X, As), Q).

%!  final(+Domain, +Program, +Values) is nondet.
%
%   Program may end here, for the value vector Values.

final(_, [], _).
final(M, [P|R], Vals) :-
    final(M, P, Vals),
    final(M, R, Vals).
final(M, test(C), Vals) :-
    holds_values(M, C, Vals).
final(M, ndet(P1, P2), Vals) :-
    (   final(M, P1, Vals)
    ;   final(M, P2, Vals)
    ).
final(M, pi(V, P), Vals) :-
    fresh(V, P, P1),
    final(M, P1, Vals).
final(_, star(_), _).
final(M, if(C, P1, P2), Vals) :-
    (   holds_values(M, C, Vals)
    ->  final(M, P1, Vals)
    ;   final(M, P2, Vals)
    ).
final(M, while(C, P), Vals) :-
    (   \+ holds_values(M, C, Vals)
    ->  true
    ;   final(M, P, Vals)
    ).
final(M, call(H), Vals) :-
    M:'$golog_proc'(H, B),
    final(M, B, Vals).
final(M, search(P), Vals) :-
    final(M, P, Vals).

%   seq(+P, +Rest, -Q): the sequence P then Rest, flattened.

seq([], R, Q) :- !,
    Q = R.
seq([P|Ps], R, Q) :- !,
    append([P|Ps], R, Q).
seq(P, R, [P|R]).

%   fresh(+V, +P, -P1): P1 is P with the variables of V renamed.

fresh(V, P, P1) :-
    term_variables(V, Local),
    term_variables(P, All),
    exclude_vars(All, Local, Outer),
    copy_term(Outer+P, Outer1+P1),
    Outer1 = Outer.

exclude_vars([], _, []).
exclude_vars([X|Xs], Local, Out) :-
    (   member(Y, Local), Y == X
    ->  Out = Out1
    ;   Out = [X|Out1]
    ),
    exclude_vars(Xs, Local, Out1).
