:- module(replay_support,
          [ replay/4                    % +Scale, +Observed, +Plan, -Beliefs
          ]).

/** <module> A plan replayed against the paper model, for the tests

The tests check the planners' plans move by move with the model itself,
not with the planners' own tables.
*/

:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/paper)).

%!  replay(+Scale, +Observed:list, +Plan:list, -Beliefs:list) is semidet.
%
%   Beliefs are the columns' beliefs after Plan from the beliefs of
%   Observed, every take checked against the precondition; fails if one
%   is not possible or a move names a column twice.

replay(Scale, Observed, Plan, Beliefs) :-
    maplist(observed_belief(Scale), Observed, Bs0),
    length(Bs0, N),
    numlist(1, N, Is),
    pairs_keys_values(Pairs, Is, Bs0),
    list_to_assoc(Pairs, A0),
    foldl(replay_move(Scale), Plan, A0, A),
    assoc_to_values(A, Beliefs).

replay_move(Scale, move(X, Y), A0, A) :-
    X =\= Y,
    get_assoc(X, A0, BX),
    take_possible(Scale, BX),
    belief_after_take(Scale, BX, BX1),
    put_assoc(X, A0, BX1, A1),
    get_assoc(Y, A1, BY),
    belief_after_put(Scale, BY, BY1),
    put_assoc(Y, A1, BY1, A).
