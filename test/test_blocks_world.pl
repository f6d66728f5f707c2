:- module(test_blocks_world, []).

/*  Tests of the simulated world and of reading and checking scenarios.  */

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/world)).
:- use_module(library(qgolog/blocks/scenario)).

random_counts(N, Max, Counts) :-
    length(Counts, N),
    maplist(random_between(0, Max), Counts).

random_plan(N, K, Plan) :-
    length(Plan, K),
    maplist(random_move(N), Plan).

random_move(N, move(F, T)) :-
    random_between(1, N, F),
    repeat,
    random_between(1, N, T),
    T \== F,
    !.

:- begin_tests(blocks_world).

test(observe_table3, Qs == [medium, small, zero, large, medium]) :-
    paper_scale(S),
    observe_counts(S, [7, 2, 0, 11, 6], Qs).

test(move_ok) :-
    execute_move(move(1, 3), [2, 0, 0], Counts, Ok),
    assertion(Counts == [1, 0, 1]),
    assertion(Ok == true).

test(move_from_empty_fails_silently) :-
    execute_move(move(2, 1), [2, 0, 0], Counts, Ok),
    assertion(Counts == [2, 0, 0]),
    assertion(Ok == false).

test(failed_moves_counted) :-
    execute_plan([1, 0], [move(1, 2), move(1, 2), move(1, 2)], Counts, Failed),
    assertion(Counts == [0, 1]),
    assertion(Failed == 2).

test(bad_move, error(domain_error(move, move(1, 1)))) :-
    execute_move(move(1, 1), [1, 1], _, _).

test(bad_column, error(domain_error(move, move(1, 4)))) :-
    execute_move(move(1, 4), [1, 1], _, _).

test(blocks_conserved, forall(between(1, 200, I))) :-
    set_random(seed(I)),
    random_between(2, 6, N),
    random_counts(N, 12, C0),
    random_between(0, 30, K),
    random_plan(N, K, Plan),
    execute_plan(C0, Plan, C, Failed),
    sum_list(C0, S0),
    sum_list(C, S),
    assertion(S =:= S0),
    assertion(Failed =< K),
    assertion(forall(member(X, C), X >= 0)).

test(achieved_interval) :-
    paper_scale(S),
    columns_achieved(S, [8, 0, 3, 4, 10, 13], [large, zero, small, small, large, large], A),
    assertion(A == [false, true, true, true, true, false]).

:- end_tests(blocks_world).

:- begin_tests(blocks_scenarios).

bad(Dict, Why) :-
    catch(scenario_from_json(Dict, _), error(qgolog(bad_scenario(_, W)), _), true),
    nonvar(W),
    W = Why.

test(defaults) :-
    scenario_from_json(_{initial:[7,2,0,11,6], goal:['S','s',medium,'M',small]}, R),
    assertion(R.goal == [small, small, medium, medium, small]),
    assertion(R.planner == search),
    assertion(R.model == paper),
    assertion(R.trace == false),
    assertion(R.scale.name == paper).

test(goal_counts) :-
    scenario_from_json(_{initial:[7,2,0,11,6], goal_counts:[4,3,8,8,3]}, R),
    assertion(R.goal == [small, small, medium, medium, small]),
    assertion(\+ get_dict(goal_counts, R, _)).

test(files, forall(member(T, [table3, table4, table5]))) :-
    format(atom(F), 'scenarios/~w.json', [T]),
    scenario_from_file(F, R),
    assertion(length(R.initial, 5)).

test(negative) :- bad(_{initial:[1,-2], goal:[z,z]}, negative(initial, -2)).
test(not_integer) :- bad(_{initial:[1,2.5], goal:[z,z]}, not_count(initial, 2.5)).
test(not_integer_atom) :- bad(_{initial:[1,x], goal:[z,z]}, not_count(initial, x)).
test(above_top) :- bad(_{initial:[1,13], goal:[z,z]}, above_top(initial, 13, 12)).
test(goal_length) :- bad(_{initial:[1,2,3], goal:[z,z]}, goal_length(2, 3)).
test(unknown_planner) :- bad(_{initial:[1], goal:[z], planner:fast}, unknown_value(planner, fast, _)).
test(unknown_key) :- bad(_{initial:[1], goal:[z], colour:red}, unknown_key(colour)).
test(missing_goal) :- bad(_{initial:[1]}, missing(goal)).
test(both_goals) :- bad(_{initial:[1], goal:[z], goal_counts:[0]}, both_goals).
test(no_columns) :- bad(_{initial:[], goal:[]}, no_columns).
test(not_object) :- bad([1,2], not_object).

test(unknown_quality, throws(error(qgolog(unknown_quality(huge, _)), _))) :-
    scenario_from_json(_{initial:[1], goal:[huge]}, _).

test(malformed_file, throws(error(qgolog(bad_file(scenario, F, json(_))), _))) :-
    tmp_file_stream(text, F, Out),
    format(Out, "{\"initial\": [1, 2", []),
    close(Out),
    scenario_from_file(F, _).

test(scale_in_file) :-
    tmp_file_stream(text, F, Out),
    absolute_file_name('scales/width3.json', Scale),
    format(Out, "{\"initial\": [3, 9, 0, 6], \"goal\": [\"M\",\"S\",\"S\",\"M\"], \"scale\": \"~w\"}", [Scale]),
    close(Out),
    scenario_from_file(F, R),
    assertion(R.scale.name == width3),
    assertion(R.goal == [medium, small, small, medium]).

:- end_tests(blocks_scenarios).
