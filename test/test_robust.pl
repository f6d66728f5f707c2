:- module(test_robust, []).

/*  Tests of the robust planner (qgolog_blocks_robust).  Probabilities are checked
    against brute force: every joint initial count of the observed
    intervals is run through the plan in a tiny world simulator (a take
    from an empty column fails and moves nothing).  The paper model's
    plan is found by a small breadth-first search over qgolog_qbelief_paper
    beliefs written here (shortest plan, first in lexical order of moves).
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(assoc)).
:- use_module(library(random)).
:- use_module(tier).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/qbelief/model)).
:- use_module(library(qgolog/qbelief/probability)).
:- use_module(library(qgolog/blocks/robust)).

table5(Observed, Goal) :-
    Observed = [medium, small, zero, medium, large],
    Goal = [large, zero, small, small, large].

%   ---- brute force over true counts ----

world_move(move(F, T), Cs0-Failed0, Cs-Failed) :-
    nth1(F, Cs0, CF),
    (   CF =:= 0
    ->  Cs = Cs0,
        Failed is Failed0 + 1
    ;   CF1 is CF - 1,
        nth1(T, Cs0, CT),
        CT1 is CT + 1,
        set_nth1(F, Cs0, CF1, Cs1),
        set_nth1(T, Cs1, CT1, Cs),
        Failed = Failed0
    ).

set_nth1(1, [_|Xs], Y, [Y|Xs]) :-
    !.
set_nth1(I, [X|Xs], Y, [X|Ys]) :-
    I1 is I - 1,
    set_nth1(I1, Xs, Y, Ys).

joint_counts(S, Observed, Counts) :-
    maplist({S}/[Q, C]>>( scale_quality_interval(S, Q, L, H), between(L, H, C) ),
            Observed, Counts).

brute_success(S, Observed, Goal, Plan, P) :-
    aggregate_all(count, joint_counts(S, Observed, _), Total),
    aggregate_all(count,
                  ( joint_counts(S, Observed, Cs0),
                    foldl(world_move, Plan, Cs0-0, Cs-0),
                    maplist({S}/[C, G]>>( scale_quality_interval(S, G, GL, GH),
                                      C >= GL, C =< GH ), Cs, Goal)
                  ),
                  Good),
    P is Good rdiv Total.

%   ---- the paper model's plan by breadth-first search ----

paper_plan(S, Observed, Goal, MaxDepth, Plan) :-
    maplist(observed_belief(S), Observed, Bs0),
    length(Observed, N),
    findall(move(X, Y), ( between(1, N, X), between(1, N, Y), X =\= Y ), Moves),
    list_to_assoc([Bs0-true], Seen),
    bfs([Bs0-[]], [], 0, MaxDepth, S, Goal, Moves, Seen, Plan).

bfs(Level, _, _, _, S, Goal, _, _, Plan) :-
    member(Bs-RPlan, Level),
    maplist(goal_holds(S), Bs, Goal),
    !,
    reverse(RPlan, Plan).
bfs(Level, _, Depth, MaxDepth, S, Goal, Moves, Seen0, Plan) :-
    Depth < MaxDepth,
    Level \== [],
    foldl(expand(S, Moves), Level, Seen0-[], Seen-RNext),
    reverse(RNext, Next),
    Depth1 is Depth + 1,
    bfs(Next, [], Depth1, MaxDepth, S, Goal, Moves, Seen, Plan).

expand(S, Moves, Bs-RPlan, Seen0-Acc0, Seen-Acc) :-
    foldl(expand_move(S, Bs, RPlan), Moves, Seen0-Acc0, Seen-Acc).

expand_move(S, Bs, RPlan, move(X, Y), Seen0-Acc0, Seen-Acc) :-
    nth1(X, Bs, BX),
    (   take_possible(S, BX)
    ->  belief_after_take(S, BX, BX1),
        set_nth1(X, Bs, BX1, Bs1),
        nth1(Y, Bs1, BY),
        belief_after_put(S, BY, BY1),
        set_nth1(Y, Bs1, BY1, Bs2),
        (   get_assoc(Bs2, Seen0, _)
        ->  Seen = Seen0,
            Acc = Acc0
        ;   put_assoc(Bs2, Seen0, true, Seen),
            Acc = [Bs2-[move(X, Y)|RPlan]|Acc0]
        )
    ;   Seen = Seen0,
        Acc = Acc0
    ).

%   ---- random small cases ----

random_case(Seed, S, Observed, Goal) :-
    set_random(seed(Seed)),
    (   Seed mod 2 =:= 0
    ->  paper_scale(S)
    ;   width_scale(2, [zero, small, medium, large], S)
    ),
    scale_quality_names(S, Names),
    random_between(1, 3, N),
    length(Observed, N),
    length(Goal, N),
    maplist({Names}/[Q]>>random_member(Q, Names), Observed),
    maplist({Names}/[Q]>>random_member(Q, Names), Goal).

random_plan(1, Plan) :-
    !,
    Plan = [].
random_plan(N, Plan) :-
    random_between(0, 6, L),
    length(Plan, L),
    maplist(random_move(N), Plan).

random_move(N, move(F, T)) :-
    random_between(1, N, F),
    repeat,
    random_between(1, N, T),
    T =\= F,
    !.

%   The best changes by enumerating every change vector with sum 0.
brute_best(S, Observed, Goal, BestP, BestMoves, BestChanges) :-
    scale_top_count(S, Top),
    maplist({S, Top}/[Q, Ds]>>( scale_quality_interval(S, Q, L, H),
                       DMin is -H, DMax is Top - L,
                       numlist(DMin, DMax, Ds) ),
            Observed, Ranges),
    findall(P-(M-Changes),
            ( maplist(member, Changes, Ranges),
              sum_list(Changes, 0),
              maplist({S}/[Q, G, D, F]>>( uniform_of(S, Q, Dist),
                                      column_change_probability(S, Dist, G, D, F) ),
                      Observed, Goal, Changes, Fs),
              foldl([F, P0, P1]>>(P1 is P0 * F), Fs, 1, P),
              aggregate_all(sum(D), ( member(D, Changes), D > 0 ), M)
            ),
            All),
    pairs_keys(All, Ps),
    max_list(Ps, BestP),
    findall(M-Changes, ( member(P-(M-Changes), All), P =:= BestP ), Tied),
    msort(Tied, [BestMoves-BestChanges|_]).

uniform_of(S, Q, Dist) :-
    probability_initial(S, Q, [], pd(Dist, _)).

beliefs_follow_plan(Model, S, Observed, Plan) :-
    maplist({Model, S}/[Q, B]>>model_initial(Model, S, Q, [], B), Observed, Bs0),
    foldl(model_move(Model, S), Plan, Bs0, _).

model_move(Model, S, move(F, T), Bs0, Bs) :-
    nth1(F, Bs0, BF),
    model_take_possible(Model, S, BF),
    model_take(Model, S, BF, BF1),
    set_nth1(F, Bs0, BF1, Bs1),
    nth1(T, Bs1, BT),
    model_put(Model, S, BT, BT1),
    set_nth1(T, Bs1, BT1, Bs).

:- begin_tests(robust_table5).

test(column1_guaranteed_with_four) :-
    paper_scale(S),
    uniform_distribution(5, 8, Dist),
    column_change_probability(S, Dist, large, 4, P4),
    assertion(P4 =:= 1),
    column_change_probability(S, Dist, large, 3, P3),
    assertion(P3 =:= 3r4).

test(column1_in_two_columns) :-
    paper_scale(S),
    robust_plan(S, [medium, medium], [large, small], [], R),
    assertion(R.changes == [4, -4]),
    assertion(R.guaranteed == true),
    assertion(R.p_success =:= 1),
    assertion(R.plan == [move(2,1), move(2,1), move(2,1), move(2,1)]).

test(whole_scenario) :-
    paper_scale(S),
    table5(Obs, Goal),
    robust_plan(S, Obs, Goal, [], R),
    assertion(R.p_success == 1r4),
    assertion(R.p_column == [1, 1r4, 1, 1, 1]),
    assertion(R.changes == [4, -1, 1, -4, 0]),
    assertion(R.moves == 5),
    assertion(R.guaranteed == false),
    assertion(R.plan == [move(2,1), move(4,1), move(4,1), move(4,1), move(4,3)]),
    plan_success_probability(S, Obs, Goal, R.plan, P, PCs),
    assertion(P == 1r4),
    assertion(PCs == [1, 1r4, 1, 1, 1]),
    brute_success(S, Obs, Goal, R.plan, PB),
    assertion(PB == 1r4).

test(paper_plan_is_worse) :-
    paper_scale(S),
    table5(Obs, Goal),
    paper_plan(S, Obs, Goal, 6, Plan),
    plan_changes(5, Plan, Changes),
    assertion(Changes == [3, -3, 3, -3, 0]),
    plan_success_probability(S, Obs, Goal, Plan, P, PCs),
    assertion(P == 9r64),
    assertion(PCs == [3r4, 1r4, 1, 3r4, 1]),
    brute_success(S, Obs, Goal, Plan, PB),
    assertion(PB == 9r64).

:- end_tests(robust_table5).

:- begin_tests(robust_exact).

test(plan_probability_brute_force, forall(between(1, 150, Seed))) :-
    random_case(Seed, S, Obs, Goal),
    length(Obs, N),
    random_plan(N, Plan),
    plan_success_probability(S, Obs, Goal, Plan, P, PCs),
    brute_success(S, Obs, Goal, Plan, PB),
    assertion(P =:= PB),
    foldl([X, A0, A]>>(A is A0 * X), PCs, 1, Prod),
    assertion(Prod =:= P).

test(optimal_against_enumeration, forall(between(1, 120, Seed))) :-
    random_case(Seed, S, Obs, Goal),
    robust_plan(S, Obs, Goal, [], R),
    brute_best(S, Obs, Goal, BestP, BestMoves, BestChanges),
    assertion(R.p_success =:= BestP),
    (   BestP > 0
    ->  assertion(R.moves =:= BestMoves),
        assertion(R.changes == BestChanges)
    ;   true
    ).

test(plan_scores_as_reported, forall(between(1, 120, Seed))) :-
    random_case(Seed, S, Obs, Goal),
    robust_plan(S, Obs, Goal, [], R),
    plan_success_probability(S, Obs, Goal, R.plan, P, PCs),
    assertion(P =:= R.p_success),
    assertion(PCs == R.p_column),
    brute_success(S, Obs, Goal, R.plan, PB),
    assertion(PB =:= R.p_success),
    assertion(( R.guaranteed == true -> P =:= 1 ; P < 1 )).

test(conserves_blocks, forall(between(1, 120, Seed))) :-
    random_case(Seed, S, Obs, Goal),
    robust_plan(S, Obs, Goal, [], R),
    sum_list(R.changes, Sum),
    assertion(Sum =:= 0),
    length(Obs, N),
    plan_changes(N, R.plan, Changes),
    assertion(Changes == R.changes),
    aggregate_all(sum(D), ( member(D, Changes), D > 0 ), Moves),
    assertion(Moves =:= R.moves),
    assertion(\+ ( member(move(F, _), R.plan), member(move(_, F), R.plan) )).

test(respects_preconditions, forall(between(1, 120, Seed))) :-
    random_case(Seed, S, Obs, Goal),
    robust_plan(S, Obs, Goal, [], R),
    (   R.p_success > 0
    ->  assertion(beliefs_follow_plan(probability, S, Obs, R.plan)),
        assertion(beliefs_follow_plan(interval, S, Obs, R.plan))
    ;   true
    ).

test(never_worse_than_paper, forall(( tier_cases(50, 200, N), between(1, N, Seed) ))) :-
    random_case(Seed, S, Obs, Goal),
    robust_plan(S, Obs, Goal, [], R),
    (   paper_plan(S, Obs, Goal, 10, Plan)
    ->  plan_success_probability(S, Obs, Goal, Plan, P, _),
        assertion(R.p_success >= P)
    ;   true
    ).

:- end_tests(robust_exact).

:- begin_tests(robust_cases).

test(already_there) :-
    paper_scale(S),
    robust_plan(S, [small, large], [small, large], [], R),
    assertion(R.plan == []),
    assertion(R.changes == [0, 0]),
    assertion(R.guaranteed == true).

test(no_columns) :-
    paper_scale(S),
    robust_plan(S, [], [], [], R),
    assertion(R.plan == []),
    assertion(R.p_success =:= 1).

test(impossible_single_column) :-
    paper_scale(S),
    robust_plan(S, [medium], [large], [], R),
    assertion(R.changes == [0]),
    assertion(R.p_success =:= 0),
    assertion(R.guaranteed == false).

test(impossible_keeps_most_columns) :-
    paper_scale(S),
    robust_plan(S, [zero, zero, medium], [large, small, medium], [], R),
    assertion(R.p_success =:= 0),
    assertion(R.changes == [0, 1, -1]),
    assertion(R.p_column == [0, 1, 3r4]).

test(given_priors) :-
    paper_scale(S),
    Priors = [[1-9r10, 4-1r10], uniform],
    robust_plan(S, [small, zero], [zero, small], [priors(Priors)], R),
    assertion(R.changes == [-1, 1]),
    assertion(R.p_success == 9r10),
    plan_success_probability(S, [small, zero], [zero, small], R.plan,
                             [priors(Priors)], P, _),
    assertion(P == 9r10).

test(prior_decides_changes) :-
    paper_scale(S),
    robust_plan(S, [small, medium], [zero, medium],
                [priors([[2-1], uniform])], R),
    assertion(R.changes == [-2, 2]),
    assertion(R.p_success == 1r2).

test(takes_from_possibly_empty_zero_column_never_pay) :-
    paper_scale(S),
    robust_plan(S, [zero, small], [zero, small], [], R),
    assertion(R.plan == []),
    assertion(R.guaranteed == true).

test(from_distributions) :-
    paper_scale(S),
    uniform_distribution(5, 8, D1),
    robust_plan_distributions(S, [D1, [0-1r2, 3-1r2]], [large, zero], R),
    assertion(R.changes == [3, -3]),
    assertion(R.p_success == 3r8).

:- end_tests(robust_cases).

:- begin_tests(robust_errors).

caught(Goal, Formal) :-
    catch(( Goal, E = none ), E0, E = E0),
    assertion(subsumes_term(error(Formal, _), E)),
    (   E = error(qgolog(_), _)
    ->  assertion(( phrase(prolog:message(E), Lines), Lines \== [] ))
    ;   true
    ).

test(length_mismatch) :-
    paper_scale(S),
    caught(robust_plan(S, [small, zero], [small], [], _),
           qgolog(length_mismatch(_, _))).

test(unknown_quality) :-
    paper_scale(S),
    caught(robust_plan(S, [small, tiny], [small, zero], [], _),
           qgolog(unknown_quality(tiny, _))).

test(bad_priors_length) :-
    paper_scale(S),
    caught(robust_plan(S, [small, zero], [small, zero], [priors([uniform])], _),
           qgolog(bad_priors(_, 2))).

test(bad_prior) :-
    paper_scale(S),
    caught(robust_plan(S, [small], [small], [priors([[1-1r2]])], _),
           qgolog(bad_prior(_, sum(1r2)))).

test(bad_move) :-
    paper_scale(S),
    caught(plan_success_probability(S, [small, zero], [small, zero],
                                    [move(1, 3)], _, _),
           qgolog(bad_move(move(1, 3), 2))),
    caught(plan_success_probability(S, [small, zero], [small, zero],
                                    [move(1, 1)], _, _),
           qgolog(bad_move(move(1, 1), 2))).

test(bad_distribution) :-
    paper_scale(S),
    caught(robust_plan_distributions(S, [[1-1r2, 2-1r4]], [small], _),
           qgolog(bad_distribution(_))),
    caught(robust_plan_distributions(S, [[2-1r2, 1-1r2]], [small], _),
           qgolog(bad_distribution(_))).

:- end_tests(robust_errors).
