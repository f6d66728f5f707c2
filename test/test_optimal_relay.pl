:- module(test_optimal_relay, []).

/*  Tests of qgolog_blocks_optimal_relay: every goal zero, the failing
    column ending on a tie from below (a relay column).  The method is
    forced (relay_plan/5 called directly) and compared with the exact
    joint search on the small cases of its family, since the planner
    itself answers those with its per-column methods.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/optimal)).
:- use_module(library(qgolog/blocks/optimal_relay)).
:- use_module(library(qgolog/blocks/optimal_search)).
:- use_module(library(qgolog/blocks/optimal_destroy), [destroy_lower_bound/4]).
:- use_module(tier).
:- use_module(replay_support).

%   family(+Counts, -Observed, -Goal): Counts = [L, M, S, Z] columns seen
%   large, medium, small and zero, every goal zero.
family([L, M, S, Z], Observed, Goal) :-
    maplist([N-Q, Qs]>>( length(Qs, N), maplist(=(Q), Qs) ),
            [L-large, M-medium, S-small, Z-zero], Groups),
    append(Groups, Observed),
    length(Observed, N),
    length(Goal, N),
    maplist(=(zero), Goal).

%   The end k(Failing, Distance, Moves) of Plan, replayed with the model
%   move by move; `invalid` if a move is not possible.
plan_key(Scale, Observed, Goal, Plan, Key) :-
    (   replay(Scale, Observed, Plan, Bs)
    ->  scale_quality_names(Scale, Names),
        foldl(column_close(Scale, Names), Bs, Goal, 0-0, F-D),
        length(Plan, L),
        Key = k(F, D, L)
    ;   Key = invalid
    ).

column_close(Scale, Names, B, G, F0-D0, F-D) :-
    (   goal_holds(Scale, B, G)
    ->  F = F0
    ;   F is F0 + 1
    ),
    B = pb(_, Main),
    once(nth0(I, Names, Main)),
    once(nth0(J, Names, G)),
    D is D0 + abs(I - J).

%   The members of the family with at most Max columns (and at least
%   two seen other than zero) that relay_plan/5 answers.
small_members(Max, Members) :-
    paper_scale(Scale),
    findall(Counts,
            ( between(0, Max, L), between(0, Max, M), between(0, Max, S),
              member(Z, [2, 6, 10]),
              L + M + S + Z =< Max,
              Counts = [L, M, S, Z],
              family(Counts, O, G),
              relay_plan(Scale, O, G, _, _) ),
            Members).

%   The relay plan replays to its key, and the exact search finds no
%   closer or shorter end.
agrees_with_search(Counts, Result) :-
    paper_scale(Scale),
    family(Counts, O, G),
    relay_plan(Scale, O, G, Plan, Key),
    plan_key(Scale, O, G, Plan, PK),
    reduced_search(Scale, O, G, SPlan, _),
    plan_key(Scale, O, G, SPlan, SK),
    (   PK == Key, SK == Key
    ->  Result = ok
    ;   Result = bad(Counts, Key, PK, SK)
    ).

:- begin_tests(optimal_relay).

test(documented_example, K-PK == k(1, 2, 12)-k(1, 2, 12)) :-
    paper_scale(S),
    family([0, 2, 0, 2], O, G),
    relay_plan(S, O, G, P, K),
    plan_key(S, O, G, P, PK).

%   Every member of the family with at most 4 columns (7 in the full
%   tier), equal to the exact search; and the two with z = 6 in 8
%   columns.
test(against_search_small, Bad-Many == []-true) :-
    tier_cases(4, 7, Max),
    small_members(Max, Members),
    length(Members, NM),
    maplist(agrees_with_search, Members, Rs),
    exclude(==(ok), Rs, Bad),
    (   NM >= 4
    ->  Many = true
    ;   Many = NM
    ).
test(against_search_z6, [forall(member(C, [[2, 0, 0, 6], [1, 1, 0, 6]]))]) :-
    agrees_with_search(C, R),
    assertion(R == ok).

%   z = 10 (the failing column is not the absorbing one) needs 12
%   columns or more; the exact search takes those with few types.
test(against_search_z10) :-
    agrees_with_search([2, 0, 0, 10], R),
    assertion(R == ok).
test(against_search_z10_full, [forall(member(C, [[3, 0, 0, 10], [1, 2, 0, 10],
                                                 [0, 4, 0, 10]])),
                               condition(tier(full))]) :-
    agrees_with_search(C, R),
    assertion(R == ok).

%   The destroying method's bound is one move short here (a relay costs
%   one take more than it counts): the issue's example, beyond the
%   per-column methods' 64 columns, now answered with one failing column
%   at distance 1 in 462 moves.
test(issue_example_70_columns) :-
    paper_scale(S),
    family([24, 20, 20, 6], O, G),
    destroy_lower_bound(S, O, G, k(1, 1, 461)),
    optimal_plan(S, O, G, P, R, M),
    assertion(M == relay),
    assertion(R == false),
    plan_key(S, O, G, P, K),
    assertion(K == k(1, 1, 462)).

%   Linear: 100,000 columns; the plan's length is the bound's.
test(many_columns) :-
    paper_scale(S),
    family([30000, 30000, 39998, 2], O, G),
    optimal_plan(S, O, G, P, R, M),
    assertion(M == relay),
    assertion(R == false),
    length(P, L),
    assertion(L =:= 30000 * 11 + 30000 * 7 + 39998 * 3 - 11 + 5).

test(declines_outside_the_family, [forall(member(C-G0, [[2, 0, 0, 3]-zero,
                                                       [2, 0, 0, 2]-small,
                                                       [0, 0, 1, 2]-zero,
                                                       [1, 0, 0, 2]-zero])),
                                   fail]) :-
    paper_scale(S),
    family(C, O, G1),
    maplist([_, G0]>>true, G1, G),
    relay_plan(S, O, G, _, _).

:- end_tests(optimal_relay).
