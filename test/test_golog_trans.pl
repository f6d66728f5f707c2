:- module(test_golog_trans, []).

/*  Every program construct, run online (qgolog_golog_interpreter) under
    the main and the vanilla semantics.

    Expected executions marked "IndiGolog a3e443e plain" were printed by
    IndiGolog's interpreters/indigolog_plain.pl (github ai-krml-uoft/
    indigolog, commit a3e443e, SWI-Prolog 9.0.4) on the same domain
    written in its syntax (with execute/2 by ask_execute/2); those marked
    "main" follow interpreters/transfinal*.pl of that commit, whose main
    interpreter needs its environment manager and was not run here.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/trans)).
:- use_module(library(qgolog/golog/interpreter)).
:- use_module(library(qgolog/golog/device)).

%   The counting domain of the vectors: a doubles-and-adds, b does
%   nothing, c(N) adds N up to 4.
counting(Procs,
         [ prim_action(a), prim_action(b),
           (prim_action(c(N)) :- member(N, [1, 2, 3])),
           poss(a, n < 8), poss(b, true), poss(c(N1), n + N1 =< 4),
           prim_fluent(n), initially(n, 0),
           causes_val(c(N2), n, V, V is n + N2),
           causes_val(a, n, V2, V2 is n * 2 + 1)
         | Procs ]).

%   run(+Procs, +Program, +Options, -Actions, -Ending)
run(Procs, Program, Options, Actions, Ending) :-
    counting(Procs, Clauses),
    with_domain_from_clauses(t, Clauses, D,
                             ( program_run(D, Program, Options, Run),
                               run_actions(Run, Actions),
                               Run = run(_, Ending, _) )).

actions(Program, Sem, Actions) :-
    run([], Program, [semantics(Sem), max_steps(20)], Actions, _).

%   vector(Name, Program, Vanilla, Main): vanilla from IndiGolog a3e443e
%   plain; main as transfinal.pl gives it (the same unless noted).
vector(search_dfs, [search([star(pi(x, c(x))), ?(n = 4)]), b],
       [c(1), c(1), c(1), c(1), b], same).
vector(search_seq, [search([pi(x, c(x)), pi(y, c(y)), ?(n = 3)]), b],
       [c(1), c(2), b], same).
vector(while_ndet, [while(n < 4, ndet(a, c(3))), b], [a, a, a, b], same).
vector(if_nested, [if(n = 0, [c(2), if(n = 2, a, b)], b)], [c(2), a], same).
vector(conc_blocked, conc(while(n < 3, c(1)), [?(n = 2), b]),
       [c(1), c(1), c(1)], same).
vector(sequence_blocked, [c(1), a, c(3)], [c(1), a], same).
vector(pconc_priority, pconc(while(n < 4, c(1)), while(n < 8, a)),
       [c(1), c(1), c(1), c(1), a], same).
vector(pi_atom_then_test, [pi(x, c(x)), ?(n > 1), b], [c(1)], same).
vector(conc_lists, conc([a, b], [c(1), c(2)]), [a, b, c(1), c(2)], same).
vector(pconc_test_first, pconc([?(n < 2), c(1), a], b), [c(1), a, b], same).
vector(while_pi, [while(n < 4, pi(k, c(k))), b], [c(1), c(1), c(1), c(1), b], same).
vector(ndet_then_test, [ndet([c(3), ?(n = 2)], [c(2), ?(n = 2)]), b], [c(3)], same).
%   main's star may end at once: [star(a), b] does b; vanilla repeats a.
vector(star_then, [star(a), b], [a, a, a, a, b], [b]).
%   iconc is final: main ends before any step, vanilla steps first.
vector(iconc_final, iconc(if(n < 4, c(2), ?(false))), [c(2), c(2)], []).
%   vanilla does the actions start_interrupts and stop_interrupts.
vector(prioritized,
       prioritized_interrupts([interrupt(n < 3, c(1)), interrupt(n < 4, a)]),
       [start_interrupts, c(1), c(1), c(1), a, stop_interrupts],
       [c(1), c(1), c(1), a]).

:- begin_tests(golog_indigolog_vectors).

test(vanilla, [forall(vector(Name, P, Vanilla, _)), true(Name-As == Name-Vanilla)]) :-
    actions(P, vanilla, As).

test(main, [forall(vector(Name, P, Vanilla, Main0)), true(Name-As == Name-Main)]) :-
    (   Main0 == same
    ->  Main = Vanilla
    ;   Main = Main0
    ),
    actions(P, main, As).

:- end_tests(golog_indigolog_vectors).

:- begin_tests(golog_constructs).

test(improper_list_sequence) :-
    actions([c(1) | [c(2), b]], main, As),
    assertion(As == [c(1), c(2), b]).

test(procedure_bodies) :-
    %   main takes the first proc/2 body, vanilla every body in order
    Procs = [proc(p, [c(3), ?(n = 1)]), proc(p, c(1))],
    run(Procs, search(p), [semantics(vanilla)], As, _),
    run(Procs, search(p), [semantics(main)], Bs, Eb),
    assertion(As == [c(1)]),
    assertion(Bs == []),
    assertion(Eb == stuck).

test(test_is_a_transition) :-
    counting([], Clauses),
    with_domain_from_clauses(t, Clauses, D,
        ( run_context(D, main, [], Cx),
          initial_state(D, S0),
          initial_situation(D, S0, Sit),
          qgolog_golog_program:program_internal(D, [?(n = 0)], top, P),
          \+ final(Cx, P, Sit),
          trans(Cx, P, Sit, P1, Sit1, Step),
          final(Cx, P1, Sit1) )),
    assertion(Step == tau).

test(test_binds_pi_variable) :-
    actions([pi(k, [?(k = 3), c(k)])], main, As),
    assertion(As == [c(3)]).

test(pi_list_and_domain) :-
    actions(search([pi([x, y], [c(x), c(y)]), ?(n = 4)]), main, As1),
    actions(search([pi((x, [3, 2]), c(x)), ?(n = 2)]), main, As2),
    actions(search([pi(x, [3, 2], c(x)), ?(n = 2)]), main, As3),
    assertion(As1 == [c(1), c(3)]),
    assertion(As2 == [c(2)]),
    assertion(As3 == [c(2)]).

%   An inner pi of the same atom is substituted too (IndiGolog's subv),
%   and once the outer choice bound it to 1, entering the inner pi
%   replaces the value 1 by a fresh variable, as subv/4 does: IndiGolog
%   a3e443e plain prints c(1) c(2) for this program.
test(pi_atom_nested_same_name) :-
    actions(search([pi(x, [c(x), pi(x, c(x))]), ?(n = 3)]), vanilla, As),
    assertion(As == [c(1), c(2)]).

test(star_n) :-
    actions([star(c(1), 2), b], vanilla, As),
    assertion(As == [c(1), c(1), b]).

test(for_over_list) :-
    actions(for(x, [3, 1], c(x)), main, As),
    assertion(As == [c(3), c(1)]).

test(wndet_commits_to_first) :-
    actions(search([wndet(c(3), c(1)), ?(n = 1)]), main, As1),
    actions(search([ndet(c(3), c(1)), ?(n = 1)]), main, As2),
    assertion(As1 == []),
    assertion(As2 == [c(1)]).

test(rndet_rconc_rpi_seeded) :-
    set_random(seed(7)),
    actions([rndet(c(1), c(2))], main, As1),
    set_random(seed(7)),
    actions([rndet(c(1), c(2))], main, As2),
    actions([rpi(x, [1, 2, 3], c(x))], main, [R]),
    actions(rconc([c(1), c(2)]), main, Cs),
    assertion(As1 == As2),
    assertion(memberchk(As1, [[c(1)], [c(2)]])),
    assertion(memberchk(R, [c(1), c(2), c(3)])),
    msort(Cs, Sorted),
    assertion(Sorted == [c(1), c(2)]).

test(rconc_two) :-
    set_random(seed(3)),
    actions(rconc([c(1), c(1)], b), main, As),
    msort(As, Sorted),
    assertion(Sorted == [b, c(1), c(1)]).

test(goal_success_failure_recovery) :-
    %   E until n >= 2 holds; when n = 1 (failure), the recovery b, c(3)
    actions(goal(n >= 2, while(true, c(1)), false, b), main, As1),
    actions(goal(n >= 4, [c(1), c(1), c(1)], n = 1, [b, c(3)]), vanilla, As2),
    assertion(As1 == [c(1), c(1)]),
    assertion(As2 == [c(1), b, c(3)]).

test(stop_interrupts_alone) :-
    actions([c(1), stop_interrupts, c(2)], main, As1),
    actions([c(1), stop_interrupts, c(2)], vanilla, As2),
    assertion(As1 == [c(1), c(2)]),
    assertion(As2 == [c(1), stop_interrupts, c(2)]).

test(persistent_test_kept_by_searchc) :-
    counting([], Clauses),
    with_domain_from_clauses(t, Clauses, D,
        ( run_context(D, main, [], Cx),
          initial_state(D, S0),
          initial_situation(D, S0, Sit),
          qgolog_golog_program:program_internal(D, searchc([c(1), ??(n = 1), c(2)]), top, P),
          trans(Cx, P, Sit, P1, _, Step) )),
    assertion(Step == tau),
    assertion(P1 = seq(act(c(1)), seq(test(n = 1), act(c(2))))).

test(rrobin) :-
    actions(rrobin([[c(1), c(1)], [b, b]]), main, As),
    assertion(As == [c(1), b, c(1), b]).

test(atomic_no_interleaving) :-
    actions(conc(atomic([c(1), c(2)]), b), main, As),
    assertion(As == [c(1), c(2), b]).

test(interrupt_with_variable) :-
    actions(prioritized_interrupts([interrupt(k, and(member(k, [3, 1]), n + k =< 4), c(k))]),
            main, As),
    assertion(As == [c(3), c(1)]).

test(gexec_and_abort_flag) :-
    run([rel_fluent(go), initially(go, true)],
        gexec(go, [c(1), abort(go), c(1)]), [], As, Ending),
    assertion(As == [c(1)]),
    assertion(Ending == final).

test(abort_ends_the_run) :-
    run([], [c(1), abort, c(1)], [], As, Ending),
    assertion(As == [c(1)]),
    assertion(Ending == aborted).

test(commit_cuts_the_search) :-
    actions(search([ndet(c(3), c(1)), commit, ?(n = 1)]), main, As1),
    actions(search([ndet(c(3), c(1)), ?(n = 1)]), main, As2),
    assertion(As1 == []),
    assertion(As2 == [c(1)]).

test(search_with_message) :-
    actions(search([pi(x, c(x)), ?(n = 2)], "plan"), main, Bs),
    assertion(Bs == [c(2)]).

test(shortest_not_first) :-
    actions(search([star(pi(x, c(x))), ?(n = 3)]), main, As1),
    actions(shortest([star(pi(x, c(x))), ?(n = 3)]), main, As2),
    assertion(As1 == [c(1), c(1), c(1)]),
    assertion(As2 == [c(3)]).

test(shortest_with_bound) :-
    actions(shortest([star(pi(x, c(x))), ?(n = 4)], K^(K is (4 - n) // 3)), main, As),
    assertion(As == [c(1), c(3)]).

test(achieve_rule) :-
    run([rule(four, n < 4, [c(3), c(1)])], [achieve(four)], [], As, _),
    assertion(As == [c(3), c(1)]).

test(time_bounds) :-
    actions([time(c(1), 30), ttime([c(1), c(2)], 30)], main, As),
    assertion(As == [c(1), c(1), c(2)]).

test(sync_same_action) :-
    actions(sync([[?(true), c(1)], ndet(b, c(1))]), main, As),
    assertion(As == [c(1)]).

test(wait_and_sim_do_nothing_online) :-
    run([prim_action(bump), poss(bump, false), exog_action(bump), causes_val(bump, n, 3, true)],
        [wait, c(1), sim(bump), c(1)], [], As, _),
    assertion(As == [c(1), c(1)]).

test(sim_projected_in_search) :-
    run([prim_action(bump), poss(bump, false), exog_action(bump), causes_val(bump, n, 3, true)],
        search([sim(bump), c(1), ?(n = 4)]), [], As, Ending),
    %   the plan is sim(bump), c(1); online the simulated bump is dropped
    %   (as IndiGolog's main cycle drops it), so the situation is not the
    %   one the plan expects and the search is done again from n = 0,
    %   where [c(1), ?(n = 4)] has no execution.
    assertion(As == []),
    assertion(Ending == stuck).

test(case_on_sensed_value) :-
    run([prim_action(look), poss(look, true), senses(look, n)],
        [look, case(look, [if(2, c(1)), if(3, b)])],
        [sensing([3])], As, Ending),
    assertion(As == [look, b]),
    assertion(Ending == final).

test(searchc_branches) :-
    run([prim_action(look), poss(look, true), rel_fluent(up),
         initially(up, false), senses(look, up)],
        searchc([look, branch(up), if(up, c(1), c(2))]),
        [sensing([true])], As, _),
    assertion(As == [look, c(1)]).

:- end_tests(golog_constructs).

:- begin_tests(golog_run).

test(sensing_outcomes_in_order) :-
    run([prim_action(look), poss(look, true), senses(look, n)],
        [look, if(n = 2, c(1), b), look, if(n = 2, c(1), b)],
        [sensing([2, 0])], As, final),
    assertion(As == [look, c(1), look, b]).

test(missing_outcome_is_an_error) :-
    run([prim_action(look), poss(look, true), senses(look, n)],
        [c(1), look, b], [], As, Ending),
    assertion(As == [c(1)]),
    assertion(Ending = error(error(qgolog(missing_sensing_outcome(look)), _))).

test(exogenous_after_nth_action) :-
    run([prim_action(bump), poss(bump, false), exog_action(bump), causes_val(bump, n, 3, true)],
        [c(1), while(n < 4, c(1))], [exog([after(1, bump)])], As, final),
    assertion(As == [c(1), c(1)]).

test(wait_brings_next_exogenous) :-
    run([prim_action(bump), poss(bump, false), exog_action(bump), causes_val(bump, n, 3, true)],
        [wait, ?(n = 3), c(1)], [exog([after(5, bump)])], As, final),
    assertion(As == [c(1)]).

test(not_exogenous, error(qgolog(not_exogenous(a)))) :-
    run([], [b], [exog([after(0, a)])], _, _).

test(undeclared_only_when_run) :-
    run([proc(broken, [jump]), proc(fine, [c(1)])], fine, [], As, final),
    run([proc(broken, [jump]), proc(fine, [c(1)])], [c(1), broken], [], Bs, E),
    assertion(As == [c(1)]),
    assertion(Bs == [c(1)]),
    assertion(E = error(error(qgolog(at(_, missing_procedure(jump/0, proc(broken/0)))), _))).

test(loop_without_acting_names_procedure) :-
    run([proc(spin, [?(true), spin])], [c(1), spin], [max_idle(500)], As, E),
    assertion(As == [c(1)]),
    assertion(E = error(error(qgolog(no_action_loop(procedure(spin), 500)), _))).

test(while_without_action_names_procedure) :-
    run([proc(idle, [c(1), while(true, ?(n > 0))])], [b, idle], [max_idle(500)], As, E),
    assertion(As == [b, c(1)]),
    assertion(E = error(error(qgolog(no_action_loop(procedure(idle/0), 500)), _))).

test(unfolding_loop_names_procedure) :-
    run([proc(deep, [deep, b])], deep, [], _, E),
    assertion(E = error(error(qgolog(unfolding_loop(deep)), _))).

test(search_bound_is_reported) :-
    run([], shortest([star(pi(x, c(x))), ?(n = 5)]), [max_nodes(3)], _, E1),
    run([], shortest([star(pi(x, c(x))), ?(n = 5)]), [], _, E2),
    assertion(E1 = error(error(qgolog(search_bound(shortest, max_nodes(3))), _))),
    assertion(E2 == stuck).

test(max_steps) :-
    run([], while(true, b), [max_steps(3)], As, E),
    assertion(As == [b, b, b]),
    assertion(E == bound(max_steps(3))).

:- end_tests(golog_run).

:- begin_tests(golog_run_device).

device_words(Args, [python3, Script|Args]) :-
    module_property(test_golog_trans, file(File)),
    file_directory_name(File, Dir),
    directory_file_path(Dir, 'devices/golog_device.py', Script).

device_run(D, Words, Program, Run) :-
    setup_call_cleanup(
        device_open(Words, [timeout(10)], Dev),
        program_run(D, Program, [device(Dev)], Run),
        device_close(Dev)).

test(device_outcomes_and_exogenous) :-
    device_words(['2', '--exog', '1', bump], Words),
    counting([prim_action(look), poss(look, true), senses(look, n),
              prim_action(bump), poss(bump, false), exog_action(bump),
              causes_val(bump, n, 0, true)], Clauses),
    with_domain_from_clauses(t, Clauses, D,
        device_run(D, Words, [c(1), look, if(n = 2, a, b), ?(n = 5)], Run)),
    Run = run(Events, Ending, _),
    %   c(1) gives n = 1, the device reports bump (n = 0), look senses 2,
    %   a gives 5
    assertion(Events == [action(c(1)), exog(bump), action(look, sensed(2)), action(a)]),
    assertion(Ending == final).

test(device_without_outcome) :-
    device_words([], Words),
    counting([prim_action(look), poss(look, true), senses(look, n)], Clauses),
    with_domain_from_clauses(t, Clauses, D,
        device_run(D, Words, [look], Run)),
    assertion(Run = run([], error(error(qgolog(missing_sensing_outcome(look)), _)), _)).

:- end_tests(golog_run_device).
