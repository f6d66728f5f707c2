:- module(test_golog_progress, []).

/*  Progression: laws evaluated before the action and applied together,
    the frame rule, preconditions, conflicting laws.
*/

:- use_module(library(plunit)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).

progress_domain(D) :-
    domain_from_clauses(prog,
                        [ (col(N) :- N = 1 ; N = 2),
                          prim_action(swap), prim_action(inc),
                          prim_action(reset), prim_action(bad),
                          prim_action(twice), prim_action(never),
                          poss(swap, true), poss(inc, count < 2),
                          poss(reset, true), poss(bad, true),
                          poss(twice, true), poss(never, false),
                          prim_fluent(a), prim_fluent(b), prim_fluent(c),
                          prim_fluent(count), rel_fluent(was_zero),
                          (prim_fluent(h(N)) :- col(N)),
                          initially(a, 1), initially(b, 2), initially(c, 5),
                          initially(count, 0), initially(was_zero, false),
                          initially(h(1), 7), initially(h(2), 8),
                          causes_val(swap, a, V, V = b),
                          causal_val(swap, b, V, V = a),
                          causes_val(inc, count, V, V is count + 1),
                          causes_true(inc, was_zero, count = 0),
                          causes_false(inc, was_zero, neg(count = 0)),
                          causes_val(reset, h(_), 0, true),
                          causes_val(bad, a, 1, true),
                          causes_val(bad, a, 2, true),
                          causes_val(twice, a, 9, true),
                          causes_val(twice, a, 9, true) ],
                        D).

:- begin_tests(golog_progress).

test(laws_evaluated_before_and_applied_together) :-
    progress_domain(D),
    initial_state(D, S0),
    state_after(D, swap, S0, S),
    state_value(S, a, A),
    state_value(S, b, B),
    assertion(A-B == 2-1),
    domain_unload(D).

test(frame_rule) :-
    progress_domain(D),
    initial_state(D, S0),
    state_after(D, swap, S0, S1),
    state_after(D, inc, S1, S),
    state_value(S, c, C),
    state_value(S, h(1), H1),
    assertion(C-H1 == 5-7),
    domain_unload(D).

test(condition_in_situation_before) :-
    progress_domain(D),
    initial_state(D, S0),
    state_after(D, inc, S0, S1),
    state_value(S1, was_zero, W1),
    state_after(D, inc, S1, S2),
    state_value(S2, was_zero, W2),
    state_value(S2, count, N),
    assertion(W1-W2-N == true-false-2),
    domain_unload(D).

test(law_over_all_instances) :-
    progress_domain(D),
    initial_state(D, S0),
    state_after(D, reset, S0, S),
    state_value(S, h(1), H1),
    state_value(S, h(2), H2),
    assertion(H1-H2 == 0-0),
    domain_unload(D).

test(same_value_twice_is_fine) :-
    progress_domain(D),
    initial_state(D, S0),
    state_after(D, twice, S0, S),
    state_value(S, a, A),
    assertion(A == 9),
    domain_unload(D).

test(conflict_names_both_laws) :-
    progress_domain(D),
    initial_state(D, S0),
    catch(state_after(D, bad, S0, _), E, true),
    domain_unload(D),
    assertion(E = error(qgolog(conflicting_effects(bad, a, 1, src(clauses(prog), 33),
                                                   2, src(clauses(prog), 34))), _)),
    message_to_codes(E, Text),
    assertion(sub_string(Text, _, _, _, "clause 33 of domain prog")),
    assertion(sub_string(Text, _, _, _, "clause 34 of domain prog")).

test(preconditions) :-
    progress_domain(D),
    initial_state(D, S0),
    findall(A, action_possible(D, A, S0), As),
    assertion(As == [swap, inc, reset, bad, twice]),
    state_after(D, inc, S0, S1),
    state_after(D, inc, S1, S2),
    assertion(\+ action_possible(D, inc, S2)),
    assertion(\+ action_possible(D, never, S0)),
    domain_unload(D).

test(undeclared_action, error(qgolog(undeclared_action(fly)))) :-
    progress_domain(D),
    initial_state(D, S0),
    call_cleanup(state_after(D, fly, S0, _), domain_unload(D)).

test(states_canonical) :-
    progress_domain(D),
    initial_state(D, S0),
    state_after(D, swap, S0, S1),
    state_after(D, swap, S1, S2),
    assertion(S2 == S0),
    assertion(ground(S1)),
    domain_unload(D).

test(state_update) :-
    progress_domain(D),
    initial_state(D, S0),
    state_update(S0, [c-42, h(2)-1], S),
    state_pairs(S, Pairs),
    assertion(Pairs == [a-1, b-2, c-42, count-0, was_zero-false, h(1)-7, h(2)-1]),
    domain_unload(D).

:- end_tests(golog_progress).

message_to_codes(E, Text) :-
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(Text),
                   print_message_lines(current_output, '', Lines)).
