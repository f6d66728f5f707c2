:- module(test_golog_eval, []).

/*  Conditions: connectives, quantifiers, comparisons with fluent terms
    anywhere inside, relational fluents, static predicates.
*/

:- use_module(library(plunit)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/eval)).

eval_domain(D) :-
    domain_from_clauses(eval,
                        [ (col(N) :- N = 1 ; N = 2 ; N = 3),
                          prim_action(noop), poss(noop, true),
                          prim_fluent(count), rel_fluent(lamp),
                          (prim_fluent(h(N)) :- col(N)),
                          prim_fluent(medium(1)), prim_fluent(name), prim_fluent(best),
                          initially(count, 4), initially(lamp, true),
                          initially(h(1), 10), initially(h(2), 20),
                          initially(h(3), 30), initially(medium(1), 0.25),
                          initially(name, zero), initially(best, 2) ],
                        D).

with_state(Goal) :-
    eval_domain(D),
    initial_state(D, S),
    call(Goal, D, S),
    domain_unload(D).

yes(C, D, S) :- holds(D, C, S).
no(C, D, S) :- \+ holds(D, C, S).

:- begin_tests(golog_eval).

test(true_false) :-
    with_state(yes(true)),
    with_state(no(false)).
test(and_or_neg) :-
    with_state(yes(and(count = 4, lamp))),
    with_state(no(and(count = 4, neg(lamp)))),
    with_state(yes(or(count = 5, lamp))),
    with_state(no(or(count = 5, neg(lamp)))),
    with_state(yes(neg(count = 5))).
test(prolog_connectives) :-
    with_state(yes((count = 4, \+ count = 3 ; false))).
test(impl_equiv) :-
    with_state(yes(impl(count = 5, false))),
    with_state(yes(equiv(count = 5, neg(lamp)))).
test(arithmetic_with_fluents) :-
    with_state(yes(count * 2 =:= h(1) - 2)),
    with_state(yes((medium(1) + 0.25) > 0.4)),
    with_state(yes(h(3) >= h(2) + h(1))),
    with_state(no(h(1) > h(2))),
    with_state(yes(count =< 4)),
    with_state(yes(count =\= 3)).
test(is_binds) :-
    eval_domain(D),
    initial_state(D, S),
    holds(D, N is h(2) - 0.25, S),
    assertion(N =:= 19.75),
    domain_unload(D).
test(term_equality) :-
    with_state(yes(name = zero)),
    with_state(yes(name \= small)),
    with_state(no(name = small)).
test(fluent_inside_fluent_argument) :-
    with_state(yes(h(best) = 20)).
test(rel_fluent_condition) :-
    with_state(yes(lamp)),
    with_state(no(neg(lamp))).
test(some_over_static) :-
    with_state(yes(some(X, and(col(X), h(X) > 25)))),
    with_state(no(some(X, and(col(X), h(X) > 35)))).
test(some_over_fluents) :-
    with_state(yes(some(X, h(X) = 20))).
test(some_list_of_variables) :-
    with_state(yes(some([X, Y], and(col(X), and(col(Y), h(X) + h(Y) =:= 50))))).
test(all_with_range) :-
    with_state(yes(all(X, and(col(X), h(X) >= 10)))),
    with_state(no(all(X, impl(col(X), h(X) > 10)))).
test(all_without_range, error(qgolog(all_needs_range(_)))) :-
    with_state(yes(all(X, X > 1))).
test(some_variable_is_local) :-
    eval_domain(D),
    initial_state(D, S),
    holds(D, and(some(X, and(col(X), h(X) > 25)), Y = X), S),
    assertion(var(Y)),
    domain_unload(D).
test(static_with_builtin) :-
    with_state(yes(and(between(1, 5, count), col(2)))).
test(fluent_value) :-
    eval_domain(D),
    initial_state(D, S),
    fluent_value(D, h(1) + count, S, V),
    assertion(V == 14),
    fluent_value(D, name, S, W),
    assertion(W == zero),
    domain_unload(D).
test(condition_goal_compiles_ground_fluents) :-
    eval_domain(D),
    condition_goal(D, count > 3, Vals, G),
    assertion(G = (arg(_, Vals, _), _ > 3)),
    domain_unload(D).

:- end_tests(golog_eval).
