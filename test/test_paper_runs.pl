:- module(test_paper_runs, []).

/*  The paper's Tables 3-5 as test vectors, the paper's domain file against
    the laws generated from the scale, and the search planner's plans
    replayed through the engine.  */

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(tier).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/solve)).
:- use_module(library(qgolog/blocks/tables)).
:- use_module(library(qgolog/blocks/search_planner)).

random_quality(Q) :-
    random_member(Q, [zero, small, medium, large]).

paper_run(table3, [7,2,0,11,6], [medium,small,zero,large,medium],
          [small,small,medium,medium,small], [4,3,8,8,3],
          [true,true,true,true,true]).
paper_run(table4, [12,8,4,9,0], [large,medium,small,large,zero],
          [medium,medium,large,medium,small], [7,7,11,5,3],
          [true,true,true,true,true]).
paper_run(table5, [5,3,0,7,10], [medium,small,zero,medium,large],
          [large,zero,small,small,large], [8,0,3,4,10],
          [false,true,true,true,true]).

:- begin_tests(paper_tables_3_5).

test(tables, forall(paper_run(T, Initial, Observed, Goal, Final, Achieved))) :-
    paper_scenario(T, Scenario),
    solve(Scenario, R),
    assertion(R.initial == Initial),
    assertion(R.observed == Observed),
    assertion(R.goal == Goal),
    assertion(R.final == Final),
    assertion(R.achieved == Achieved),
    assertion(R.reached == true),
    assertion(R.failed == 0).

test(table3_plan, Plan == [[1,2],[1,3],[1,3],[4,3],[4,3],[4,3],[5,3],[5,3],[5,3]]) :-
    paper_scenario(table3, S),
    solve(S, R),
    Plan = R.plan.

test(table5_column1_believed_large) :-
    paper_scenario(table5, S),
    solve(S, R),
    assertion(R.believed == [large, zero, small, small, large]).

test(plain_bfs_same_plans, forall(between(1, 6, Seed))) :-
    paper_scale(Scale),
    set_random(seed(Seed)),
    length(Observed, 3),
    maplist(random_quality, Observed),
    length(Goal, 3),
    maplist(random_quality, Goal),
    search_plan(Scale, Observed, Goal, [heuristic(false)], P1, R1, _),
    search_plan(Scale, Observed, Goal, [], P2, R2, _),
    assertion(P1-R1 == P2-R2).

test(trace_keys) :-
    paper_scenario(table5, S),
    solve(S.put(trace, true), R),
    length(R.trace, N),
    assertion(N =:= R.moves + 1),
    R.trace = [T0|_],
    assertion(T0.action == null),
    assertion(T0.counts == [5,3,0,7,10]),
    last(R.trace, TN),
    assertion(TN.counts == [8,0,3,4,10]).

:- end_tests(paper_tables_3_5).

%   Random sequences of possible moves from a belief vector, with the
%   beliefs after each.
random_moves(_, _, 0, []) :- !.
random_moves(Scale, Bs0, K, [M|Ms]) :-
    length(Bs0, N),
    findall(move(X, Y),
            ( between(1, N, X), nth1(X, Bs0, B), take_possible(Scale, B),
              between(1, N, Y), X =\= Y ),
            Moves),
    (   Moves == []
    ->  M = none, Ms = []
    ;   random_member(M, Moves),
        apply_move(Scale, M, Bs0, Bs),
        K1 is K - 1,
        random_moves(Scale, Bs, K1, Ms)
    ).

apply_move(Scale, move(X, Y), Bs0, Bs) :-
    nth1(X, Bs0, BX0), belief_after_take(Scale, BX0, BX),
    nth1(X, Bs0, _, R1), nth1(X, Bs1, BX, R1),
    nth1(Y, Bs1, BY0), belief_after_put(Scale, BY0, BY),
    nth1(Y, Bs1, _, R2), nth1(Y, Bs, BY, R2).

same_values(S1, S2) :-
    state_pairs(S1, P1),
    state_pairs(S2, P2),
    maplist(same_pair, P1, P2).

same_pair(F-V1, F-V2) :-
    (   number(V1)
    ->  V1 =:= V2
    ;   V1 == V2
    ).

replay(D, Plan, S0, S) :-
    foldl(replay_step(D), Plan, S0, S).

replay_step(D, A, S0, S) :-
    action_possible(D, A, S0),
    state_after(D, A, S0, S).

%   Walk both domains along the same moves, comparing every fluent.
lockstep(DF, DG, Moves, SF0, SG0) :-
    foldl(lockstep_move(DF, DG), Moves, SF0-SG0, _).

lockstep_move(DF, DG, A, SF0-SG0, SF-SG) :-
    assertion(action_possible(DF, A, SF0)),
    assertion(action_possible(DG, A, SG0)),
    state_after(DF, A, SF0, SF),
    state_after(DG, A, SG0, SG),
    assertion(same_values(SF, SG)).

:- begin_tests(paper_domain_file).

test(file_equals_generated_laws, forall(( tier_cases(15, 60, N), between(1, N, Seed) ))) :-
    paper_scale(Scale),
    Observed = [medium, small, zero, large, medium],
    Goal = [small, small, medium, medium, small],
    domain_load('domains/moving_blocks.pl', DF),
    blocks_domain(Scale, Observed, Goal, DG, _),
    initial_state(DF, SF),
    initial_state(DG, SG),
    assertion(same_values(SF, SG)),
    set_random(seed(Seed)),
    maplist(observed_belief(Scale), Observed, Bs0),
    random_moves(Scale, Bs0, 40, Moves0),
    exclude(==(none), Moves0, Moves),
    lockstep(DF, DG, Moves, SF, SG),
    domain_unload(DF),
    domain_unload(DG).

test(search_plans_replay, forall(( tier_cases(5, 10, N), between(1, N, Seed) ))) :-
    paper_scale(Scale),
    set_random(seed(Seed)),
    scale_quality_names(Scale, Qs),
    length(Observed, 3), maplist(random_quality, Observed),
    length(Goal, 3), maplist(random_quality, Goal),
    assertion(is_list(Qs)),
    search_plan(Scale, Observed, Goal, [], Plan, Reached, _),
    blocks_domain(Scale, Observed, Goal, D, _),
    initial_state(D, S0),
    assertion(replay(D, Plan, S0, _)),
    maplist(observed_belief(Scale), Observed, Bs0),
    foldl(apply_move(Scale), Plan, Bs0, Bs),
    (   Reached == true
    ->  assertion(maplist(goal_holds(Scale), Bs, Goal))
    ;   true
    ),
    domain_unload(D).

:- end_tests(paper_domain_file).
