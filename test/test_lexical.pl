:- module(test_lexical, []).

/*  Tests of qgolog_blocks_lexical, the paper's planner made exact: the
    lexical-first shortest plan (or the lexical-first shortest plan to
    the closest situation), pinned on the paper's tables and the cases of
    issue 11, and compared plan for plan with the brute-force planner
    qgolog_blocks_brute and the engine's search (qgolog_blocks_search_planner,
    `--planner engine`) on seeded random cases of several scales.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/lexical)).
:- use_module(library(qgolog/blocks/lexical_context), [context_ids/3]).
:- use_module(library(qgolog/blocks/optimal), [optimal_plan/5]).
:- use_module(library(qgolog/blocks/brute)).
:- use_module(library(qgolog/blocks/search_planner)).
:- use_module(library(qgolog/blocks/solve)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/success)).
:- use_module(tier).
:- use_module(scale_support).

%   Seeded random (observed, goal) pairs of N columns on Scale.
random_cases(Scale, Seed, N, Count, Cases) :-
    set_random(seed(Seed)),
    scale_quality_names(Scale, Names),
    length(Cases, Count),
    maplist(random_case(Names, N), Cases).

random_case(Names, N, O-G) :-
    length(O, N),
    length(G, N),
    maplist(random_quality(Names), O),
    maplist(random_quality(Names), G).

random_quality(Names, Q) :-
    random_member(Q, Names).

same_as_brute(Scale, O-G) :-
    lexical_plan(Scale, O, G, P, R),
    brute_plan(Scale, O, G, P2, R2),
    assertion(P-R == P2-R2).

plan_length(Scale, O, G, L, R, C) :-
    lexical_plan(Scale, O, G, P, R, Stats),
    length(P, L),
    C = Stats.closeness.

:- begin_tests(lexical_paper).

test(table3) :-
    paper_scale(S),
    lexical_plan(S, [medium,small,zero,large,medium],
                 [small,small,medium,medium,small], P, R),
    assertion(R == true),
    assertion(P == [move(1,2), move(1,3), move(1,3), move(4,3), move(4,3),
                    move(4,3), move(5,3), move(5,3), move(5,3)]).

%   The paper's final true counts (DESIGN.md) follow from the plan.
test(table4_final_counts, F == [7,7,11,5,3]) :-
    solve(_{initial:[12,8,4,9,0], goal:[medium,medium,large,medium,small]}, R),
    F = R.final.

test(table5_final_counts, F-A == [8,0,3,4,10]-[false,true,true,true,true]) :-
    solve(_{initial:[5,3,0,7,10], goal:[large,zero,small,small,large]}, R),
    F = R.final,
    A = R.achieved.

test(already_there, P-R == []-true) :-
    paper_scale(S),
    lexical_plan(S, [small, zero], [small, zero], P, R).

test(nothing_can_move, P-R == []-false) :-
    paper_scale(S),
    lexical_plan(S, [zero, zero], [small, zero], P, R).

:- end_tests(lexical_paper).

:- begin_tests(lexical_issue11).

%   solve --initial 6,7,6 --goal Z,Z,S: seen medium x 3; unreachable.
test(three_columns_unreachable, L-R-C == 14-false-(1-2)) :-
    paper_scale(S),
    plan_length(S, [medium,medium,medium], [zero,zero,small], L, R, C).

%   --initial 3,11,1,5,11 --goal Z,Z,M,S,S: reachable in 26 moves.
test(five_columns_26_moves, L-R-C == 26-true-(0-0)) :-
    paper_scale(S),
    plan_length(S, [small,large,small,medium,large],
                [zero,zero,medium,small,small], L, R, C).

test(five_columns_26_moves_plan) :-
    paper_scale(S),
    same_as_brute_plan(S, [small,large,small,medium,large],
                       [zero,zero,medium,small,small],
                       [move(1,2),move(1,2),move(1,2),move(2,5),move(2,5),
                        move(2,5),move(2,5),move(2,5),move(2,5),move(2,5),
                        move(2,5),move(2,5),move(2,5),move(2,5),move(3,5),
                        move(3,5),move(4,5),move(4,5),move(4,5),move(5,3),
                        move(5,3),move(5,3),move(5,3),move(5,3),move(5,3),
                        move(5,3)]).

%   12 columns seen medium, goal zero x 11 then small: unreachable.
test(twelve_columns_unreachable, L-R-C == 77-false-(1-2)) :-
    paper_scale(S),
    length(O, 12),
    maplist(=(medium), O),
    length(G0, 11),
    maplist(=(zero), G0),
    append(G0, [small], G),
    plan_length(S, O, G, L, R, C).

%   9 columns whose closest plans destroy blocks at the top of two
%   columns in turn: the bounds say 46 moves, the plan has 47, and the
%   optimal planner refuses 9 columns here (its exact search takes 8),
%   so the search must prove 46 short on its own (about 9,600
%   situations, 8 s: the full tier only).  The optimal planner's refusal
%   is checked in both tiers.
test(nine_columns_two_absorbers, [condition(tier(full)), L-R-C == 47-false-(1-1)]) :-
    paper_scale(S),
    two_absorbers(O, G),
    plan_length(S, O, G, L, R, C).

%   The search that goes on without a limit on situations where the
%   optimal planner refuses (past 20,000 situations towards the bound)
%   gives the same plan as the search with the limit.
test(unlimited_bound_plan_same) :-
    paper_scale(S),
    lexical_context(S, SC),
    O = [large, medium, zero, medium, large],
    G = [zero, zero, small, small, zero],
    lexical_plan(S, O, G, P0, false),
    lexical_memory_new(M),
    context_ids(SC, O, Ids0),
    qgolog_blocks_lexical:unlimited_bound_plan(SC, O, G, M, Ids0, P, T, _, _),
    lexical_memory_free(M),
    assertion(P == P0),
    assertion(T == 1-1).

test(nine_columns_two_absorbers_optimal_refuses,
     [error(qgolog(optimal_limit(search, 9, 8)))]) :-
    paper_scale(S),
    two_absorbers(O, G),
    optimal_plan(S, O, G, _, _).

:- end_tests(lexical_issue11).

two_absorbers([small,medium,large,small,large,large,zero,medium,zero],
              [zero,zero,small,zero,zero,zero,zero,zero,zero]).

%   The 26-move plan, as the brute-force planner found it (65 s, so it is
%   pinned here rather than recomputed).
same_as_brute_plan(S, O, G, Expected) :-
    lexical_plan(S, O, G, P, true),
    assertion(P == Expected).

:- begin_tests(lexical_random).

test(paper_two_columns_vs_brute) :-
    paper_scale(S),
    random_cases(S, 11, 2, 30, Cases),
    maplist(same_as_brute(S), Cases).

test(paper_three_columns_vs_brute) :-
    paper_scale(S),
    random_cases(S, 12, 3, 30, Cases),
    maplist(same_as_brute(S), Cases).

test(paper_four_columns_vs_brute) :-
    paper_scale(S),
    tier_cases(3, 40, N),
    random_cases(S, 13, 4, N, Cases),
    maplist(same_as_brute(S), Cases).

%   Unreachable goals only (the closest situation), 3 columns.
test(paper_unreachable_vs_brute) :-
    paper_scale(S),
    tier_cases(15, 200, N),
    random_cases(S, 18, 3, 200, Cases0),
    include(unreachable(S), Cases0, Cases1),
    length(Cases1, Len),
    Take is min(N, Len),
    length(Cases, Take),
    append(Cases, _, Cases1),
    assertion(Take >= 10),
    maplist(same_as_brute(S), Cases).

test(width3_vs_brute) :-
    scale_named(width3, S),
    random_cases(S, 14, 3, 20, Cases),
    maplist(same_as_brute(S), Cases).

test(fine_vs_brute) :-
    scale_named(fine, S),
    random_cases(S, 15, 3, 12, Cases),
    maplist(same_as_brute(S), Cases).

%   The engine's search (--planner engine) gives the same plans.
test(paper_vs_engine) :-
    paper_scale(S),
    random_cases(S, 16, 2, 10, Cases2),
    random_cases(S, 17, 3, 2, Cases3),
    append(Cases2, Cases3, Cases),
    forall(member(O-G, Cases),
           ( lexical_plan(S, O, G, P, R),
             search_plan(S, O, G, [max_nodes(1000000), closest_nodes(1000000)],
                         P2, R2, Stats),
             assertion(\+ get_dict(bound, Stats, _)),
             assertion(P-R == P2-R2) )).

:- end_tests(lexical_random).

unreachable(S, O-G) :-
    lexical_plan(S, O, G, _, false).

%   The plans of a multiset's arrangements, planned together with one
%   memory (as the experiments do), are the plans of each pair alone.
:- begin_tests(lexical_class).

test(class_plans_equal_single_plans) :-
    paper_scale(S),
    lexical_context(S, C),
    tier_cases(4, 40, N),
    random_cases(S, 21, 5, N, Cases),
    forall(member(O-G, Cases),
           ( class_of(O, G, Arrs),
             lexical_class_plans(C, Arrs, Plans),
             forall(nth1(I, Arrs, O1-G1),
                    ( nth1(I, Plans, Plan),
                      lexical_plan(S, O1, G1, P1, R1),
                      assertion(Plan == P1-R1) )) )).

%   One memory shared by many multisets (the experiment shares one per
%   goal multiset): its entries carry the target, so plans do not change.
test(shared_memory_equal_single_plans) :-
    paper_scale(S),
    lexical_context(S, C),
    tier_cases(6, 60, N),
    random_cases(S, 22, 4, N, Cases),
    lexical_memory_new(M),
    call_cleanup(
        forall(member(O-G, Cases),
               ( class_of(O, G, Arrs0),
                 first_arrangements(Arrs0, 6, Arrs),
                 lexical_class_plans(C, M, Arrs, Plans),
                 forall(nth1(I, Arrs, O1-G1),
                        ( nth1(I, Plans, Plan),
                          lexical_plan(S, O1, G1, P1, R1),
                          assertion(Plan == P1-R1) )) )),
        lexical_memory_free(M)).

%   The experiment with every goal plans per multiset class and counts
%   through the canonical order; per pair (method brute: each pair
%   planned alone and run on every configuration) it gives the same
%   counts.
test(experiment_class_counts_equal_pairwise) :-
    Options = [columns(3), max(4), width(2), planner(search), jobs(2)],
    experiment_setting(Options, Setting),
    success_experiment(Setting, [], R1),
    success_experiment(Setting, [method(brute)], R2),
    assertion(R1.counts == R2.counts),
    assertion(R1.plans == R2.plans).

%   The same for the brute-force oracle's plans (pairwise).
test(experiment_search_equals_brute_planner) :-
    experiment_setting([columns(2), max(6), width(2), planner(search)], S1),
    experiment_setting([columns(2), max(6), width(2), planner(brute)], S2),
    success_experiment(S1, [], R1),
    success_experiment(S2, [], R2),
    assertion(R1.counts == R2.counts).

%   The fallback towards the optimal planner's closeness (used when the
%   goal and the closeness bound are out of reach) gives the same plans.
test(optimal_target_fallback_same_plans) :-
    paper_scale(S),
    lexical_context(S, C),
    tier_cases(20, 300, N),
    random_cases(S, 23, 4, N, Cases),
    forall(member(O-G, Cases),
           ( lexical_plan(S, O, G, P, _),
             qgolog_blocks_lexical:memo_new(M),
             call_cleanup(
                 ( qgolog_blocks_lexical_context:context_ids(C, O, Ids0),
                   qgolog_blocks_lexical:optimal_target_plan(C, O, G, Ids0, M,
                                                             P2, _, _, _) ),
                 qgolog_blocks_lexical:memo_free(M)),
             assertion(P == P2) )).

:- end_tests(lexical_class).

%   Every distinct arrangement of the columns of O-G, O-G first.
class_of(O, G, [O-G|Arrs]) :-
    pairs_keys_values(Cols, O, G),
    msort(Cols, Sorted),
    findall(P, distinct_permutation(Sorted, P), Ps),
    findall(O1-G1,
            ( member(P, Ps), pairs_keys_values(P, O1, G1), O1-G1 \== O-G ),
            Arrs).

distinct_permutation([], []) :-
    !.
distinct_permutation(List, [X|Perm]) :-
    sort(List, Distinct),
    member(X, Distinct),
    selectchk(X, List, Rest),
    distinct_permutation(Rest, Perm).

first_arrangements(Arrs, N, First) :-
    length(Arrs, Len),
    (   Len =< N
    ->  First = Arrs
    ;   length(First, N),
        append(First, _, Arrs)
    ).

:- begin_tests(lexical_solve).

test(search_is_lexical_and_exhaustive) :-
    solve(_{initial:[3,11,1,5,11], goal:[zero,zero,medium,small,small]}, R),
    assertion(R.planner == search),
    assertion(R.moves == 26),
    assertion(R.reached == true),
    assertion(\+ get_dict(exhaustive, R, _)).

test(engine_planner_same_plan) :-
    Req = _{initial:[7,2,0,11,6], goal:[small,small,medium,medium,small]},
    solve(Req.put(planner, engine), RE),
    solve(Req, RS),
    assertion(RE.planner == engine),
    assertion(RE.plan == RS.plan).

%   11 columns where the optimal planner refuses (no method of its own
%   proves a plan, and its exact search takes 8 columns): `--planner
%   optimal` answers with the lexical planner's plan, a shortest plan to
%   the closest situation (68 moves), and says so.
test(optimal_refusal_answered_by_search) :-
    Req = _{initial:[2,11,0,11,11,2,11,11,2,0,6],
            goal:[zero,zero,zero,zero,zero,zero,zero,zero,small,zero,zero]},
    solve(Req.put(planner, optimal), RO),
    solve(Req, RS),
    assertion(RO.planner == optimal),
    assertion(RO.proved_by == search),
    assertion(RO.moves == 68),
    assertion(RO.plan == RS.plan).

test(mismatch, error(qgolog(column_count_mismatch(2, 1)), _)) :-
    paper_scale(S),
    lexical_plan(S, [small, zero], [small], _, _).

test(unknown_quality, error(qgolog(unknown_quality(huge, _)), _)) :-
    paper_scale(S),
    lexical_plan(S, [small, zero], [huge, zero], _, _).

test(too_many_columns, error(qgolog(lexical_too_many_columns(13, 12)), _)) :-
    paper_scale(S),
    length(O, 13),
    maplist(=(small), O),
    lexical_plan(S, O, O, _, _).

test(too_many_columns_message) :-
    once(message_to_codes(error(qgolog(lexical_too_many_columns(13, 12)), _), Text)),
    assertion(sub_string(Text, _, _, _, "at most 12 columns, not 13")).

:- end_tests(lexical_solve).

message_to_codes(E, Text) :-
    phrase(prolog:message(E), [Format-Args]),
    format(string(Text), Format, Args).
