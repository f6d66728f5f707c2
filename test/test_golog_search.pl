:- module(test_golog_search, []).

/*  Programs and search: every construct, pi with fresh variables,
    termination on loops with finitely many states, bounds, iterative
    deepening returning exactly the breadth-first execution, search_best.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/search)).

counter(D) :-
    absolute_file_name(qgolog('domains/counter.pl'), File, [access(read)]),
    domain_load(File, D).

%   grid(+W, +H, -D): a W x H grid, start (1,1); W*H reachable states.
grid(W, H, D) :-
    domain_from_clauses(grid,
                        [ prim_action(right), prim_action(left),
                          prim_action(up), prim_action(down),
                          prim_fluent(x), prim_fluent(y),
                          poss(right, x < W), poss(left, x > 1),
                          poss(up, y < H), poss(down, y > 1),
                          causes_val(right, x, V, V is x + 1),
                          causes_val(left, x, V, V is x - 1),
                          causes_val(up, y, V, V is y + 1),
                          causes_val(down, y, V, V is y - 1),
                          initially(x, 1), initially(y, 1) ],
                        D).

%   loop(-D): act(1..3) moves a position around a ring of 5; done can
%   only become true by finish, possible at position 4.
loop(D) :-
    domain_from_clauses(loop,
                        [ (step(N) :- between(1, 3, N)),
                          (prim_action(act(N)) :- step(N)),
                          prim_action(finish),
                          poss(act(_), true), poss(finish, pos = 4),
                          prim_fluent(pos), rel_fluent(done),
                          initially(pos, 0), initially(done, false),
                          causes_val(act(N), pos, V, V is (pos + N) mod 5),
                          causes_true(finish, done, true) ],
                        D).

run(D, P, R) :-
    search_program(D, P, [], R).

actions(D, P, As) :-
    run(D, P, found(As, _, _)).

:- begin_tests(golog_programs).

test(sequence_and_empty) :-
    counter(D),
    actions(D, [add(1), [add(2), no_op], []], As),
    actions(D, [], E),
    assertion(As == [add(1), add(2)]),
    assertion(E == []),
    domain_unload(D).

test(test_construct) :-
    counter(D),
    actions(D, [add(2), ?(count = 2), add(1)], As),
    run(D, [add(2), ?(count = 3)], R),
    assertion(As == [add(2), add(1)]),
    assertion(R = no_execution(_)),
    domain_unload(D).

test(ndet_program_order) :-
    counter(D),
    actions(D, ndet(add(2), add(1)), As),
    actions(D, ndet([add(1), add(1)], add(2)), Bs),
    assertion(As == [add(2)]),
    assertion(Bs == [add(2)]),
    domain_unload(D).

test(unbound_action_arguments) :-
    counter(D),
    actions(D, [add(_), ?(count = 2)], As),
    assertion(As == [add(2)]),
    domain_unload(D).

test(pi_real_variable) :-
    counter(D),
    actions(D, [pi(N, add(N)), ?(count > 2)], As),
    assertion(As == [add(3)]),
    domain_unload(D).

test(pi_fresh_each_round) :-
    counter(D),
    actions(D, while(count < 5, pi(N, add(N))), As),
    assertion(As == [add(2), add(3)]),
    domain_unload(D).

test(pi_list_of_variables) :-
    grid(3, 3, D),
    actions(D, [pi([A, B], [A, B]), ?(and(x = 2, y = 2))], As),
    assertion(As == [right, up]),
    domain_unload(D).

test(variable_program_is_any_action) :-
    grid(3, 3, D),
    actions(D, [star(pi(A, A)), ?(and(x = 3, y = 2))], As),
    assertion(As == [right, right, up]),
    domain_unload(D).

test(star) :-
    counter(D),
    actions(D, [star(add(1)), ?(count = 3)], As),
    assertion(As == [add(1), add(1), add(1)]),
    domain_unload(D).

test(if_then_else) :-
    counter(D),
    actions(D, [if(lamp_on, add(1), add(2)), switch_on,
                if(lamp_on, add(1), add(2))], As),
    actions(D, if(count > 0, add(1)), Bs),
    assertion(As == [add(2), switch_on, add(1)]),
    assertion(Bs == []),
    domain_unload(D).

test(while) :-
    counter(D),
    actions(D, while(count < 3, add(1)), As),
    assertion(As == [add(1), add(1), add(1)]),
    domain_unload(D).

test(procedures_with_arguments) :-
    counter(D),
    actions(D, reach(7), As),
    actions(D, main, Bs),
    assertion(As == [add(1), add(3), add(3)]),
    assertion(Bs == [add(2), add(3), add(3), switch_on]),
    domain_unload(D).

%   search/1 is IndiGolog's depth-first search: the first execution in
%   program order (main semantics: leaving the star is tried first, then
%   add(1) ...), not the shortest; shortest/1 is the breadth-first one.
test(search_construct) :-
    counter(D),
    actions(D, [search([star(pi(N, add(N))), ?(count = 4)]), switch_on], As),
    actions(D, [shortest([star(pi(N, add(N))), ?(count = 4)]), switch_on], Bs),
    assertion(As == [add(1), add(1), add(1), add(1), switch_on]),
    assertion(Bs == [add(1), add(3), switch_on]),
    domain_unload(D).

test(search_commits_to_its_plan) :-
    counter(D),
    run(D, [search([star(pi(N, add(N))), ?(count >= 3)]), ?(count = 4)], R1),
    run(D, [[star(pi(N, add(N))), ?(count >= 3)], ?(count = 4)], R2),
    assertion(R1 = no_execution(_)),
    assertion(R2 = found([add(1), add(3)], _, _)),
    domain_unload(D).

test(final_state_and_stats) :-
    counter(D),
    run(D, [add(3), switch_off], R1),
    run(D, [add(2), switch_on], found(_, S, Stats)),
    state_pairs(S, Pairs),
    assertion(R1 = no_execution(_)),
    assertion(Pairs == [count-2, lamp_on-true]),
    assertion(Stats.depth == 2),
    domain_unload(D).

test(unknown_construct_at_top, error(qgolog(missing_procedure(jump/1, top)))) :-
    counter(D),
    call_cleanup(run(D, jump(1), _), domain_unload(D)).

test(bad_construct_at_top, error(qgolog(unknown_construct(while(true))))) :-
    counter(D),
    call_cleanup(run(D, while(true), _), domain_unload(D)).

test(recursive_procedure) :-
    domain_from_clauses(rec,
                        [ prim_action(a), poss(a, true),
                          prim_fluent(n), initially(n, 0),
                          causes_val(a, n, V, V is n + 1),
                          proc(upto(K), if(n < K, [a, upto(K)], [])) ],
                        D),
    actions(D, upto(3), As),
    domain_unload(D),
    assertion(As == [a, a, a]).

%   p calls itself before any transition: stopped.  A test is a
%   transition, so [?(true), p] only loops through tests: the search
%   sees the cycle and finds no execution.
test(unfolding_without_action, error(qgolog(unfolding_loop(p)))) :-
    domain_from_clauses(loop2, [prim_action(a), poss(a, true),
                                proc(p, [p, a])], D),
    call_cleanup(run(D, p, _), domain_unload(D)).

test(testing_loop_has_no_execution) :-
    domain_from_clauses(loop3, [prim_action(a), poss(a, true),
                                proc(p, [?(true), p])], D),
    run(D, p, R),
    domain_unload(D),
    assertion(R = no_execution(_)).

:- end_tests(golog_programs).

:- begin_tests(golog_search).

%   A rule that recurses without end passes the loader; at search time
%   the step's inference limit stops it with a clear error.
test(endless_condition_is_bounded, error(qgolog(step_limit(_)))) :-
    with_domain_from_clauses(
        loopy,
        [ prim_action(a), prim_fluent(f), initially(f, 0),
          (loop(X) :- loop(X)),
          poss(a, loop(f)),
          causal_val(a, f, 1, true) ],
        D,
        search_program(D, [a], [], _)).

test(terminates_on_finite_loop) :-
    loop(D),
    run(D, while(neg(done), pi(X, act(X))), R),
    assertion(R = no_execution(_)),
    domain_unload(D).

test(finite_loop_with_exit) :-
    loop(D),
    actions(D, while(neg(done), ndet(pi(X, act(X)), finish)), As),
    assertion(As == [act(1), act(3), finish]),
    domain_unload(D).

test(expands_each_configuration_once) :-
    grid(4, 5, D),
    run(D, [star(pi(A, A)), ?(false)], R),
    assertion(R = no_execution(_{nodes:20, depth:_})),
    domain_unload(D).

test(shortest_first_in_program_order) :-
    grid(4, 4, D),
    actions(D, [star(pi(A, A)), ?(and(x = 3, y = 3))], As),
    assertion(As == [right, right, up, up]),
    domain_unload(D).

test(max_depth_bound) :-
    grid(4, 4, D),
    search_program(D, [star(pi(A, A)), ?(and(x = 4, y = 4))],
                   [max_depth(5)], R),
    assertion(R = bound_reached(_{nodes:_, depth:5, bound:max_depth(5)})),
    domain_unload(D).

test(max_depth_exhausted_is_no_execution) :-
    counter(D),
    search_program(D, [add(1), add(1)], [max_depth(5)], R),
    assertion(R = found(_, _, _)),
    search_program(D, [add(1), ?(false)], [max_depth(5)], R2),
    assertion(R2 = no_execution(_)),
    domain_unload(D).

test(max_nodes_bound) :-
    grid(4, 4, D),
    search_program(D, [star(pi(A, A)), ?(false)], [max_nodes(7)], R),
    assertion(R = bound_reached(_{nodes:7, depth:_, bound:max_nodes(7)})),
    domain_unload(D).

test(start_state_option) :-
    grid(4, 4, D),
    initial_state(D, S0),
    state_update(S0, [x-3, y-3], S),
    search_program(D, [star(pi(A, A)), ?(and(x = 4, y = 4))], [state(S)], R),
    assertion(R = found([right, up], _, _)),
    domain_unload(D).

test(search_best_reachable) :-
    counter(D),
    search_best(D, star(pi(N, add(N))), distance_to(8), [], R),
    assertion(R = found([add(2), add(3), add(3)], _, _)),
    domain_unload(D).

test(search_best_unreachable_goal) :-
    counter(D),
    search_best(D, [star(pi(N, add(N))), ?(count < 7)], distance_to(10), [], R),
    assertion(R = found([add(3), add(3)], _, _)),
    domain_unload(D).

test(search_best_nothing_final) :-
    counter(D),
    search_best(D, [add(1), ?(false)], distance_to(0), [], R),
    assertion(R = no_execution(_)),
    domain_unload(D).

:- end_tests(golog_search).

distance_to(Target, State, Key) :-
    state_value(State, count, C),
    Key is abs(C - Target).

:- begin_tests(golog_heuristic).

zero(_, 0).

manhattan(TX, TY, State, H) :-
    state_value(State, x, X),
    state_value(State, y, Y),
    H is abs(TX - X) + abs(TY - Y).

count_needed(Target, State, H) :-
    state_value(State, count, C),
    H is max(0, ceiling((Target - C) / 3)).

case(grid(5, 4), [star(pi(A, A)), ?(and(x = 4, y = 3))], zero).
case(grid(5, 4), [star(pi(A, A)), ?(and(x = 4, y = 3))], manhattan(4, 3)).
case(grid(5, 4), [star(pi(A, A)), ?(and(x = 1, y = 1)), ?(false)], manhattan(1, 1)).
case(grid(4, 4), [star(ndet(up, pi(A, A))), ?(and(x = 2, y = 4))], manhattan(2, 4)).
case(grid(4, 4), [while(x < 3, pi(A, A)), ?(y = 2)], zero).
case(counter, [star(pi(N, add(N))), ?(count = 8)], count_needed(8)).
case(counter, [star(pi(N, add(N))), ?(count = 8)], zero).
case(counter, main, zero).
case(counter, [star(pi(N, add(N))), switch_on, star(pi(M, add(M))), ?(count = 9)],
     count_needed(9)).
case(loop, while(neg(done), ndet(pi(X, act(X)), finish)), zero).
case(loop, while(neg(done), pi(X, act(X))), zero).

make(grid(W, H), D) :- grid(W, H, D).
make(counter, D) :- counter(D).
make(loop, D) :- loop(D).

test(same_execution_as_breadth_first, forall(case(Dom, P, H))) :-
    make(Dom, D),
    search_program(D, P, [], R1),
    search_program(D, P, [heuristic(H)], R2),
    domain_unload(D),
    result_core(R1, C1),
    result_core(R2, C2),
    assertion(C1 == C2).

test(heuristic_expands_fewer_nodes) :-
    grid(8, 8, D),
    P = [star(pi(A, A)), ?(and(x = 8, y = 8))],
    search_program(D, P, [], found(As1, _, S1)),
    search_program(D, P, [heuristic(manhattan(8, 8))], found(As2, _, S2)),
    domain_unload(D),
    assertion(As1 == As2),
    assertion(S2.nodes < S1.nodes).

:- end_tests(golog_heuristic).

result_core(found(As, S, _), found(As, S)).
result_core(no_execution(_), no_execution).
result_core(bound_reached(_), bound_reached).
