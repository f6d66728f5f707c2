:- module(test_lexical_knapsack, []).

/*  Tests of the lexical search's bounds (qgolog_blocks_lexical_context,
    qgolog_blocks_lexical_knapsack): the knapsack bound of a situation
    against qgolog_blocks_plan_bound on the observed starts and against
    exact distances from a breadth-first search on situations off the
    starts; the memoised ways against the plain ones; both bounds the
    same in every order of the columns after a move, at up to 12 columns.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(assoc)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/lexical)).
:- use_module(library(qgolog/blocks/lexical_context)).
:- use_module(library(qgolog/blocks/lexical_bound)).
:- use_module(library(qgolog/blocks/plan_bound)).
:- use_module(tier).
:- use_module(scale_support).

strong(Ctx, Ids, H) :-
    setup_call_cleanup(trie_new(M), strong_lower(Ctx, Ids, M, H),
                       trie_destroy(M)).

%   exact_distances(+Ctx0, +SC, +Goal, +Ids0, -Best, -Dist): breadth-first
%   over every situation reachable from Ids0: Best the best closeness
%   F-D of any of them, Dist the fewest moves to one of that closeness.
exact_distances(Ctx, Ids0, Best, Dist) :-
    length(Ids0, N),
    list_to_assoc([Ids0-0], Seen0),
    bfs([Ids0], 0, N, Ctx, Seen0, Seen),
    assoc_to_list(Seen, Pairs),
    findall(C-D, ( member(Ids-D, Pairs), ids_closeness(Ctx, Ids, C) ), CDs),
    msort(CDs, [Best-Dist|_]).

bfs([], _, _, _, Seen, Seen) :-
    !.
bfs(Front, D, N, Ctx, Seen0, Seen) :-
    D1 is D + 1,
    foldl(expand(N, Ctx, D1), Front, []-Seen0, Next-Seen1),
    bfs(Next, D1, N, Ctx, Seen1, Seen).

expand(N, Ctx, D1, Ids, Next0-Seen0, Next-Seen) :-
    findall(Ids1, ( between(1, N, X), between(1, N, Y),
                    moved_ids(Ctx, Ids, X, Y, Ids1) ), Succ),
    foldl(visit(D1), Succ, Next0-Seen0, Next-Seen).

visit(D, Ids, Next0-Seen0, Next-Seen) :-
    (   get_assoc(Ids, Seen0, _)
    ->  Next = Next0, Seen = Seen0
    ;   put_assoc(Ids, Seen0, D, Seen),
        Next = [Ids|Next0]
    ).

%   paper_case(+O, +G, +Target, -Scale, -Ids, -Ctx): the paper scale,
%   the start's belief ids and the pair context towards Target.
paper_case(O, G, Target, S, Ids, Ctx) :-
    paper_scale(S),
    lexical_context(S, SC),
    context_ids(SC, O, Ids),
    pair_context(SC, G, Target, Ctx).

%   walked_situation(+SC, +O, +G, +MaxWalk, -Ids, -Ctx, -Dist): the
%   situation Ids after 0..MaxWalk random moves from the start O, the
%   pair context Ctx towards the best closeness reachable from it, and
%   Dist the exact fewest moves to that closeness.
walked_situation(SC, O, G, MaxWalk, Ids, Ctx, Dist) :-
    context_ids(SC, O, Ids0),
    pair_context(SC, G, 0-0, Ctx0),
    random_between(0, MaxWalk, K),
    random_walk(Ctx0, Ids0, K, Ids),
    exact_distances(Ctx0, Ids, Best, Dist),
    pair_context(SC, G, Best, Ctx).

%   A seeded random situation: K random possible moves from the observed
%   start.
random_walk(_, Ids, 0, Ids) :-
    !.
random_walk(Ctx, Ids0, K, Ids) :-
    length(Ids0, N),
    findall(I, ( between(1, N, X), between(1, N, Y),
                 moved_ids(Ctx, Ids0, X, Y, I) ), Succ),
    (   Succ == []
    ->  Ids = Ids0
    ;   random_member(Ids1, Succ),
        K1 is K - 1,
        random_walk(Ctx, Ids1, K1, Ids)
    ).

random_qualities(Names, N, Qs) :-
    length(Qs, N),
    maplist(random_quality(Names), Qs).

random_quality(Names, Q) :-
    random_member(Q, Names).

%   On a random situation of a random case: every bound is at most the
%   exact distance to the best closeness (within_budget/4 holds for
%   every budget from it on), the memoised ways (which also count the
%   last move's put) are at least as strong as the plain ones, and no
%   bound calls the best closeness out of reach.
bounds_admissible(Scale, SC, N, Seed) :-
    set_random(seed(Seed)),
    scale_quality_names(Scale, Names),
    random_qualities(Names, N, O),
    random_qualities(Names, N, G),
    walked_situation(SC, O, G, 6, Ids, Ctx, Dist),
    strong(Ctx, Ids, HS),
    state_lower(Ctx, Ids, HC),
    setup_call_cleanup(trie_new(M), state_lower(Ctx, M, Ids, HM),
                       trie_destroy(M)),
    assertion(HS \== inf),
    assertion(HS =< Dist),
    assertion(HC =< Dist),
    assertion(HM =< Dist),
    (   Dist > 0
    ->  assertion(HM >= HC)
    ;   true
    ),
    (   Dist > 0
    ->  forall(between(0, 2, E),
               ( R is max(0, Dist - 2 + E),
                 (   within_budget(Ctx, Ids, R) -> W3 = yes ; W3 = no ),
                 setup_call_cleanup(trie_new(M2),
                                    (   within_budget(Ctx, M2, Ids, R)
                                    ->  W4 = yes
                                    ;   W4 = no
                                    ),
                                    trie_destroy(M2)),
                 (   W4 == yes
                 ->  assertion(W3 == yes)
                 ;   true
                 ),
                 (   R >= Dist
                 ->  assertion(W4 == yes)
                 ;   true
                 ),
                 same_in_every_order(Ctx, Ids, R, W4) ))
    ;   true
    ).

%   destroying_admissible(+SC, +O, +G): on the start O (goal G) and on
%   a situation a random walk from it, the knapsack bound is at most the
%   exact distance to the closest situation reachable from there.
destroying_admissible(SC, O, G) :-
    walked_situation(SC, O, G, 3, Ids, Ctx, Dist),
    strong(Ctx, Ids, H),
    assertion(H \== inf),
    assertion(H =< Dist).

%   The order the bounds take the columns in after a move X-Y (the moved
%   pair first for the ways, last for the knapsack's folds), with one
%   memory shared by all the orders, changes neither bound.
same_in_every_order(Ctx, Ids, R, W) :-
    length(Ids, N),
    strong(Ctx, Ids, HS),
    setup_call_cleanup(
        ( trie_new(MW), trie_new(MS) ),
        forall(( between(1, N, X), between(1, N, Y), X =\= Y ),
               ( (   within_budget(Ctx, MW, Ids, X-Y, R)
                 ->  assertion(W == yes)
                 ;   assertion(W == no)
                 ),
                 strong_lower(Ctx, Ids, X-Y, MS, HXY),
                 assertion(HXY == HS) )),
        ( trie_destroy(MW), trie_destroy(MS) )).

:- begin_tests(lexical_knapsack).

%   Where the lexical search's own bound is one move short (blocks must
%   be destroyed at the top of column 1), the knapsack bound is the
%   exact length of the lexical plan, 42, as plan_bound's.
test(destroying_bound_exact) :-
    O = [large,large,large,large,medium],
    G = [small,zero,zero,zero,small],
    paper_case(O, G, 1-1, S, Ids, Ctx),
    strong(Ctx, Ids, HS),
    state_lower(Ctx, Ids, HC),
    plan_lower_bound(S, O, G, Key),
    lexical_plan(S, O, G, P, false, Stats),
    length(P, L),
    assertion(HS == 42),
    assertion(HC == 41),
    assertion(Key == k(1, 1, 42)),
    assertion(L == 42),
    assertion(Stats.closeness == 1-1).

%   On the observed starts the knapsack bound is at least plan_bound's
%   length when its best closeness is the target.
test(at_least_plan_bound) :-
    paper_scale(S),
    lexical_context(S, SC),
    scale_quality_names(S, Names),
    tier_cases(60, 600, Count),
    forall(between(1, Count, Seed),
           ( set_random(seed(Seed)),
             random_qualities(Names, 5, O),
             random_qualities(Names, 5, G),
             plan_lower_bound(S, O, G, k(F, D, L)),
             context_ids(SC, O, Ids),
             pair_context(SC, G, F-D, Ctx),
             strong(Ctx, Ids, H),
             assertion(H \== inf),
             assertion(H >= L) )).

test(admissible_paper) :-
    paper_scale(S),
    lexical_context(S, SC),
    tier_cases(40, 400, Count),
    forall(between(1, Count, Seed),
           ( N is 2 + Seed mod 2,
             bounds_admissible(S, SC, N, Seed) )).

%   Starts where blocks must be destroyed (columns seen large or medium,
%   goals zero or small), at 4 columns: the knapsack's coupling of the
%   way through the top with the takes (module header) is then at work,
%   and the bounds stay at most the exact distances.
test(admissible_destroying_four_columns) :-
    paper_scale(S),
    lexical_context(S, SC),
    tier_cases(1, 12, Count),
    forall(between(1, Count, Seed),
           ( set_random(seed(Seed)),
             random_qualities([large, medium, zero], 4, O),
             random_qualities([zero, small], 4, G),
             destroying_admissible(SC, O, G) )).

%   After move(1,4) from [large, medium, zero, medium, large] towards
%   [zero, zero, small, small, zero] (closest: one column failing by 1),
%   the knapsack's four measures give 29 moves, one short: the column
%   through the top (4) and the takes (of 1, 2 and 5) are different
%   columns' words.  Coupled, the bound is 30, the exact distance, and
%   the search expands only the plan's 30 situations (90 before).
test(via_top_takes) :-
    O = [large, medium, zero, medium, large],
    G = [zero, zero, small, small, zero],
    paper_case(O, G, 1-1, S, Ids0, Ctx),
    moved_ids(Ctx, Ids0, 1, 4, Ids1),
    strong(Ctx, Ids1, H1),
    strong(Ctx, Ids0, H0),
    lexical_plan(S, O, G, P, false, Stats),
    length(P, L),
    assertion(H0 == 30),
    assertion(H1 == 30),
    assertion(L == 30),
    assertion(Stats.nodes == 30).

%   Along the lexical plans of random 8- and 12-column cases (each
%   situation on a plan is exactly as far from the target as the rest
%   of the plan is long), with the budget of its successors: whenever
%   takes_excluded/5 refutes every move out of a column at once, each
%   of those moves is refuted one by one too (within_budget/5 fails on
%   its successor), and the plan's own next move is never among them.
%   The refutations do happen (many columns per case).
test(group_refutation_sound) :-
    paper_scale(S),
    lexical_context(S, SC),
    scale_quality_names(S, Names),
    tier_cases(2, 12, Count),
    findall(Excluded,
            ( member(N, [8, 12]),
              between(1, Count, Seed),
              set_random(seed(Seed)),
              random_qualities(Names, N, O),
              random_qualities(Names, N, G),
              lexical_plan(S, O, G, Plan, _, Stats),
              Stats.closeness = Target,
              context_ids(SC, O, Ids0),
              pair_context(SC, G, Target, Ctx),
              plan_group_checks(Ctx, Plan, Ids0, 0, Excluded) ),
            Counts),
    sum_list(Counts, Total),
    assertion(Total > 0).

plan_group_checks(_, [], _, E, E).
plan_group_checks(Ctx, [move(XP, YP)|Moves], Ids, E0, E) :-
    length(Moves, R1),
    column_types(Ctx, Ids, Types),
    length(Ids, N),
    findall(X, ( between(1, N, X), group_excluded(Ctx, Ids, Types, X, R1) ), Xs),
    assertion(\+ memberchk(XP, Xs)),
    forall(( member(X, Xs), between(1, N, Y), Y =\= X,
             moved_ids(Ctx, Ids, X, Y, Ids1) ),
           assertion(\+ setup_call_cleanup(
                             trie_new(M),
                             within_budget(Ctx, M, Ids1, X-Y, R1),
                             trie_destroy(M)))),
    length(Xs, NX),
    E1 is E0 + NX,
    moved_ids(Ctx, Ids, XP, YP, Ids2),
    plan_group_checks(Ctx, Moves, Ids2, E1, E).

%   Column X can give, and takes_excluded/5 refutes all its moves with
%   budget R1 (the other columns' codes in their order).
group_excluded(Ctx, Ids, Types, X, R1) :-
    arg(3, Ctx, TakeT),
    nth1(X, Ids, IdX),
    arg(IdX, TakeT, Next),
    Next > 0,
    nth1(X, Types, TX),
    TX1 is TX - IdX + Next,
    findall(T, ( nth1(I, Types, T), I =\= X ), Others),
    setup_call_cleanup(trie_new(M),
                       takes_excluded(Ctx, M, Others, TX1, R1),
                       trie_destroy(M)).

test(admissible_other_scales) :-
    tier_cases(15, 150, Count),
    forall(member(Name, [width3, fine]),
           ( scale_named(Name, S),
             lexical_context(S, SC),
             forall(between(1, Count, Seed),
                    bounds_admissible(S, SC, 2, Seed)) )).

%   At 5, 8 and 12 columns (too many for exact distances), on situations
%   a random walk away from random starts, towards the closeness of the
%   plan_bound knapsack: the ways' and the knapsack's bounds do not
%   depend on the order they take the columns in after a move.
test(order_free_many_columns) :-
    paper_scale(S),
    lexical_context(S, SC),
    scale_quality_names(S, Names),
    tier_cases(3, 30, Count),
    forall(( member(N, [5, 8, 12]), between(1, Count, Seed) ),
           ( set_random(seed(Seed)),
             random_qualities(Names, N, O),
             random_qualities(Names, N, G),
             plan_lower_bound(S, O, G, k(F, D, _)),
             context_ids(SC, O, Ids0),
             pair_context(SC, G, 0-0, Ctx0),
             random_between(0, 4, K),
             random_walk(Ctx0, Ids0, K, Ids),
             pair_context(SC, G, F-D, Ctx),
             setup_call_cleanup(trie_new(M), state_lower(Ctx, M, Ids, H),
                                trie_destroy(M)),
             (   H == inf
             ->  true
             ;   forall(between(-1, 1, E),
                        ( R is max(0, H + E),
                          setup_call_cleanup(
                              trie_new(M1),
                              (   within_budget(Ctx, M1, Ids, R)
                              ->  W = yes
                              ;   W = no
                              ),
                              trie_destroy(M1)),
                          same_in_every_order(Ctx, Ids, R, W) ))
             ) )).

:- end_tests(lexical_knapsack).
