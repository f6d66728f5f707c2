:- module(test_golog_language, []).

/*  What IndiGolog users write, loaded and evaluated as IndiGolog's
    eval/eval_bat.pl does (issue 10, items 1-3, 7, 8): every declaration,
    the interface clauses and directives of real domain files, conditions
    with atom variables, procedures used as conditions, unknown fluents,
    sensing, open fluents, lazily instantiated actions, library(sandbox)
    and the bound on one evaluation.  Domains are our own
    (test/golog_domains/lift.pl and inline clause lists).
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(solution_sequences)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/eval)).
:- use_module(library(qgolog/golog/progress)).

lift_file(File) :-
    absolute_file_name(qgolog('test/golog_domains/lift.pl'), File,
                       [access(read)]).

%   Loading prints a warning per note; the tests check the notes
%   themselves, so the warnings are kept off the test output.
quietly(Goal) :-
    setup_call_cleanup(asserta((user:message_hook(qgolog_note(_), warning, _) :- true), Ref),
                       Goal,
                       erase(Ref)).

:- meta_predicate with_lift(2).

with_lift(Goal) :-
    lift_file(File),
    quietly(domain_load(File, D)),
    initial_state(D, S),
    call_cleanup(call(Goal, D, S), domain_unload(D)).

yes(C, D, S) :- assertion(holds(D, C, S)).
no(C, D, S) :- assertion(\+ holds(D, C, S)).

message_text(E, Text) :-
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(Text0),
                   print_message_lines(current_output, '', Lines)),
    split_string(Text0, "", "\n", [Text]).

:- begin_tests(golog_language_load).

test(interface_clauses_noted) :-
    lift_file(File),
    quietly(domain_load(File, D)),
    domain_notes(D, Notes),
    domain_unload(D),
    include([note(_, W)]>>(W = interface_clause(_)), Notes, Interface),
    assertion(Interface == [ note(src(File, 14), interface_clause(execute/2)),
                             note(src(File, 15), interface_clause(exog_occurs/1)),
                             note(src(File, 63), interface_clause(main/0)) ]),
    assertion(memberchk(note(src(File, 61), missing_procedure(fly/0, proc(broken/0))),
                        Notes)).

test(interface_clauses_counted) :-
    domain_from_clauses(t, [ actionNum(up, 1), actionNum(down, 2), actionNum(open, 3),
                             prim_action(up), poss(up, true) ], D),
    domain_notes(D, Notes),
    domain_unload(D),
    assertion(Notes == [note(src(clauses(t), 1), interface_clauses(actionNum/2, 3))]).

test(note_printed_as_warning_with_line) :-
    lift_file(File),
    message_text(error(qgolog(at(src(File, 14), interface_clause(execute/2))), _), _),
    phrase(prolog:message(qgolog_note(at(src(File, 14), interface_clause(execute/2)))), Lines),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)),
    assertion(sub_string(Text, _, _, _, ":14: ignored the clause of execute/2")).

test(fluents_and_unknown) :-
    with_lift(fluents_and_unknown_).
fluents_and_unknown_(D, S) :-
    domain_fluents(D, Fs),
    assertion(Fs == [alarm, at, weight, button(1), button(2), button(3),
                     button(4), button(5), button(6)]),
    state_pairs(S, Pairs),
    assertion(Pairs == [alarm-false, at-2, button(1)-off, button(2)-off,
                        button(3)-on, button(4)-off, button(5)-on, button(6)-off]),
    assertion(\+ state_value(S, weight, _)).

test(rule_bodies_call_declarations) :-
    with_lift(rule_bodies_).
rule_bodies_(D, S) :-
    %  initially(button(N), off) :- ..., \+ initially(button(N), on)
    assertion(state_value(S, button(4), off)),
    %  prim_action(A) :- exog_action(A)
    assertion(domain_action(D, call_at(2))),
    assertion(domain_exog_action(D, call_at(6))),
    state_after(D, call_at(4), S, S1),
    assertion(state_value(S1, button(4), on)).

test(actions_in_declaration_order) :-
    with_lift(actions_order_).
actions_order_(D, _) :-
    findall(A, domain_action(D, clear(A)), Ns),
    assertion(Ns == [1, 2, 3, 4, 5, 6]),
    domain_actions(D, As),
    length(As, N),
    assertion(N == 21).

test(directives_accepted) :-
    Text = ":- dynamic f/1.\n:- multifile g/1.\n:- discontiguous poss/2.\n\c
            :- use_module(library(lists)).\n:- use_module(library(apply), [maplist/3]).\n\c
            :- ensure_loaded(library(lists)).\n:- set_prolog_flag(double_quotes, codes).\n\c
            :- style_check(-singleton).\nprim_action(a).\nposs(a, true).\n",
    tmp_file_stream(text, File, Out),
    write(Out, Text),
    close(Out),
    call_cleanup(domain_load(File, D), delete_file(File)),
    assertion(domain_actions(D, [a])),
    domain_unload(D).

test(directive_refused_names_line,
     error(qgolog(at(src(_, 2), directive(consult(other)))))) :-
    tmp_file_stream(text, File, Out),
    write(Out, "prim_action(a).\n:- consult(other).\n"),
    close(Out),
    call_cleanup(domain_load(File, _), delete_file(File)).

%   A generated card game: 52 cards, 291,720 ground actions.  Loading
%   must not enumerate them: it stays far below the inferences that
%   enumerating them takes (deterministic, not a time limit).
card_clauses([ suit(S) :- member(S, [clubs, diamonds, hearts, spades]),
               rank(R) :- between(1, 13, R),
               (card(c(S, R)) :- suit(S), rank(R)),
               (prim_action(swap(C1, C2, K)) :- card(C1), card(C2), C1 \== C2,
                                                between(1, 110, K)),
               (prim_fluent(holder(C)) :- card(C)),
               (initially(holder(C), deck) :- card(C)),
               poss(swap(C1, C2, _), holder(C1) = deck),
               causes_val(swap(C1, _, K), holder(C1), hand(K), true) ]).

test(big_domain_loads_lazily) :-
    card_clauses(Cs),
    call_with_inference_limit(domain_from_clauses(cards, Cs, D), 1_000_000, R),
    assertion(R \== inference_limit_exceeded),
    initial_state(D, S),
    A = swap(c(hearts, 12), c(spades, 1), 107),
    call_with_inference_limit(( action_possible(D, A, S),
                                state_after(D, A, S, S1) ),
                              1_000_000, R1),
    assertion(R1 \== inference_limit_exceeded),
    assertion(state_value(S1, holder(c(hearts, 12)), hand(107))),
    assertion(\+ action_possible(D, A, S1)),
    assertion(\+ domain_action(D, swap(c(hearts, 12), c(hearts, 12), 1))),
    findall(K, domain_action(D, swap(c(clubs, 1), c(clubs, 2), K)), Ks),
    assertion(length(Ks, 110)),
    %  an unbound action streams the 291,720 actions one at a time: the
    %  first three possible ones come without compiling all of them
    call_with_inference_limit(findall(A3, limit(3, action_possible(D, A3, S)), As3),
                              5_000_000, R3),
    assertion(R3 \== inference_limit_exceeded),
    assertion(As3 == [swap(c(clubs, 1), c(clubs, 2), 1),
                      swap(c(clubs, 1), c(clubs, 2), 2),
                      swap(c(clubs, 1), c(clubs, 2), 3)]),
    domain_unload(D).

test(open_fluents_and_unbound_actions) :-
    domain_from_clauses(open,
                        [ prim_action(say(_)), poss(say(_), true),
                          rel_fluent(said(_)), initially(said(_), false),
                          prim_fluent(count), initially(count, 0),
                          causes_true(say(X), said(X), true),
                          causes_val(say(_), count, N, N is count + 1) ],
                        D),
    initial_state(D, S0),
    assertion(state_value(S0, said(hello), false)),
    assertion(domain_action(D, say(hello))),
    assertion(\+ domain_action(D, _)),
    state_after(D, say('hello world'), S0, S1),
    state_after(D, say(bye), S1, S2),
    assertion(state_value(S2, said('hello world'), true)),
    assertion(state_value(S2, said(bye), true)),
    assertion(state_value(S2, said(other), false)),
    assertion(state_value(S2, count, 2)),
    assertion(holds(D, and(said(bye), neg(said(other))), S2)),
    state_pairs(S2, Pairs),
    assertion(Pairs == [count-2, said(bye)-true, said('hello world')-true]),
    state_update(S2, [said(bye)-false], S3),
    state_after(D, say('hello world'), S1, S1b),
    state_update(S1b, [count-2], S3b),
    assertion(S3 == S3b),
    domain_unload(D).

:- end_tests(golog_language_load).

:- begin_tests(golog_language_conditions).

%   The expected truth values of atoms_/2, lists_/2, procs_/2, binds_/2
%   and unknown_/2 were also obtained by running IndiGolog's own
%   eval/eval_bat.pl (commit a3e443e of ai-krml-uoft/indigolog, under
%   SWI-Prolog 9.0.4) on the same declarations with holds(C, []): they
%   agree on every condition (kwhether/1 included, as no sensing is in
%   the history there).
test(atom_variables_substituted) :-
    with_lift(atoms_).
atoms_(D, S) :-
    forall(member(C,
            [ some(n, button(n) = on),
              some(n, and(button(n) = on, n > 4)),
              all(n, impl(level(n), or(button(n) = on, button(n) = off))),
              %  nested binders of the same atom: the inner one renames again
              some(n, and(button(n) = on, some(n, and(button(n) = on, n < 4)))),
              %  lists of atom variables
              some([n, m], and(button(n) = on, and(button(m) = on, n + m =:= 8))),
              know(at) ]),
           yes(C, D, S)),
    forall(member(C,
            [ some(n, and(button(n) = on, n > 5)),
              all(n, impl(level(n), button(n) = on)),
              some([n, m], and(button(n) = on, and(button(m) = on, n + m =:= 9))) ]),
           no(C, D, S)).

test(subv_exact) :-
    term_substituted(n, X, f(n, g(n), n(1), 'n', [n|n], m), T),
    assertion(T == f(X, g(X), n(1), X, [X|X], m)),
    term_substituted(g(n), Y, f(g(n), g(m)), T2),
    assertion(T2 == f(Y, g(m))),
    term_substituted(V, Z, f(V, W), T3),
    assertion(T3 == f(Z, W)).

test(and_or_lists_not) :-
    with_lift(lists_).
lists_(D, S) :-
    yes(and([at = 2, button(3) = on, neg(alarm)]), D, S),
    no(and([at = 2, button(3) = off]), D, S),
    yes(or([at = 1, at = 3, button(5) = on]), D, S),
    no(or([at = 1, at = 3]), D, S),
    yes(not(alarm), D, S),
    yes(and([]), D, S),
    no(or([]), D, S).

test(procedures_as_conditions) :-
    with_lift(procs_).
procs_(D, S) :-
    yes(below(3), D, S),
    no(below(2), D, S),
    yes(above(1), D, S),
    yes(and(waiting(5), neg(waiting(4))), D, S),
    yes(some(n, and(waiting(n), below(n))), D, S).

test(holds_binds_free_variables) :-
    with_lift(binds_).
binds_(D, S) :-
    findall(N, holds(D, button(N) = on, S), Ns),
    assertion(Ns == [3, 5]),
    findall(N, holds(D, waiting(N), S), Ws),
    assertion(Ws == [3, 5]),
    findall(M, holds(D, M is at * 10, S), Ms),
    assertion(Ms == [20]).

test(sorts) :-
    domain_from_clauses(sorts,
                        [ colour([red, green, blue]),
                          (prim_fluent(paint(C)) :- domain(C, colour)),
                          (initially(paint(C), V) :- domain(C, colour),
                                                    ( C == red -> V = 3 ; V = 1 )),
                          prim_action(a), poss(a, true) ],
                        D),
    initial_state(D, S),
    assertion(holds(D, some((c, colour), paint(c) = 3), S)),
    assertion(\+ holds(D, all((c, colour), paint(c) = 1), S)),
    assertion(holds(D, all((c, [green, blue]), paint(c) = 1), S)),
    assertion(holds(D, some((X, colour), and(paint(X) = 1, X = blue)), S)),
    domain_unload(D).

test(unknown_fluent_conditions) :-
    with_lift(unknown_).
unknown_(D, S) :-
    no(weight > 0, D, S),
    no(weight =< 0, D, S),
    yes(neg(weight > 0), D, S),
    no(know(weight), D, S),
    no(kwhether(weight), D, S),
    yes(kwhether(at), D, S),
    %  ring's law needs weight: it does not fire while weight is unknown
    state_after(D, ring, S, S1),
    assertion(state_value(S1, alarm, false)).

test(sensing_and_forget) :-
    with_lift(sensing_).
sensing_(D, S) :-
    assertion(domain_sensing_action(D, look(3))),
    assertion(\+ domain_sensing_action(D, up)),
    state_after(D, look(4), S, S1),
    state_sensed(D, look(4), on, S1, S2),
    assertion(state_value(S2, button(4), on)),
    state_update(S2, [weight-600], S3),
    assertion(holds(D, know(weight), S3)),
    state_after(D, ring, S3, S4),
    assertion(state_value(S4, alarm, true)),
    %  forget(up, weight): weight is unknown again after up
    state_after(D, up, S4, S5),
    assertion(\+ state_value(S5, weight, _)),
    assertion(state_value(S5, at, 3)),
    assertion(\+ holds(D, kwhether(weight), S5)).

test(senses_5) :-
    domain_from_clauses(thermo,
                        [ prim_action(read_temp), poss(read_temp, true),
                          prim_fluent(temp), rel_fluent(hot), prim_fluent(offset),
                          initially(offset, 10), initially(hot, false),
                          senses(read_temp, T, temp, T2, T2 is T + offset),
                          senses(read_temp, T, hot, true, T > 30),
                          senses(read_temp, T, hot, false, T =< 30) ],
                        D),
    initial_state(D, S0),
    state_after(D, read_temp, S0, S1),
    state_sensed(D, read_temp, 35, S1, S2),
    assertion(state_value(S2, temp, 45)),
    assertion(state_value(S2, hot, true)),
    state_sensed(D, read_temp, 12, S2, S3),
    assertion(state_value(S3, temp, 22)),
    assertion(state_value(S3, hot, false)),
    domain_unload(D).

test(cache_accepted) :-
    domain_from_clauses(c, [ prim_fluent(f), cache(f), initially(f, 1),
                             prim_action(a), poss(a, f = 1) ], D),
    initial_state(D, S),
    assertion(action_possible(D, a, S)),
    domain_unload(D).

:- end_tests(golog_language_conditions).

:- begin_tests(golog_language_safety).

test(sandbox_proves_safe_builtins) :-
    Clauses = [ (label(N, L) :- format(string(L), "floor ~w", [N])),
                (prim_fluent(name(N)) :- between(1, 2, N)),
                (initially(name(N), L) :- label(N, L)),
                prim_fluent(die),
                (initially(die, X) :- random_between(1, 1000, X)),
                prim_action(roll), poss(roll, true),
                causes_val(roll, die, X, random_between(1, 1000, X)) ],
    set_random(seed(42)),
    domain_from_clauses(safe, Clauses, D1),
    set_random(seed(42)),
    domain_from_clauses(safe, Clauses, D2),
    initial_state(D1, S1),
    initial_state(D2, S2),
    assertion(state_value(S1, name(2), "floor 2")),
    state_value(S1, die, V1),
    state_value(S2, die, V2),
    assertion(V1 == V2),
    assertion(between(1, 1000, V1)),
    state_after(D1, roll, S1, S3),
    state_value(S3, die, V3),
    assertion(between(1, 1000, V3)),
    maplist(domain_unload, [D1, D2]).

test(sandbox_refuses_with_file_and_line) :-
    tmp_file_stream(text, File, Out),
    write(Out, "prim_action(a).\nposs(a, true).\nhelper(X) :- open(X, write, _).\n"),
    close(Out),
    catch(call_cleanup(domain_load(File, _), delete_file(File)), E, true),
    assertion(E = error(qgolog(at(src(File, 3), refused(open(_, write, _)))), _)),
    message_text(E, Text),
    assertion(sub_string(Text, _, _, _, ":3: library(sandbox) does not prove the goal")),
    assertion(\+ sub_string(Text, _, _, _, "\n")).

test(condition_builtin_refused,
     error(qgolog(at(src(clauses(t), 2), unsafe_goal(shell(ls), _))))) :-
    domain_from_clauses(t, [prim_action(a), poss(a, shell(ls))], _).

test(condition_calls_variable_refused,
     error(qgolog(at(src(clauses(t), 2), _)))) :-
    domain_from_clauses(t, [prim_action(a), poss(a, call(_))], _).

test(looping_rule_stopped_naming_it) :-
    domain_from_clauses(loop,
                        [ (spin(X) :- spin(X)),
                          prim_action(a), poss(a, spin(1)) ],
                        D),
    initial_state(D, S),
    current_prolog_flag(qgolog_eval_inferences, Old),
    setup_call_cleanup(set_prolog_flag(qgolog_eval_inferences, 50_000),
                       catch(action_possible(D, a, S), E, true),
                       set_prolog_flag(qgolog_eval_inferences, Old)),
    domain_unload(D),
    assertion(E = error(qgolog(eval_exhausted(spin(1), 50_000)), _)),
    message_text(E, Text),
    assertion(sub_string(Text, _, _, _, "spin/1")),
    assertion(sub_string(Text, _, _, _, "qgolog_eval_inferences")).

test(endless_action_declaration_stopped) :-
    domain_from_clauses(endless,
                        [ (prim_action(b(X)) :- between(1, inf, X)),
                          poss(b(_), true) ],
                        D),
    initial_state(D, S),
    current_prolog_flag(qgolog_max_actions, Old),
    setup_call_cleanup(set_prolog_flag(qgolog_max_actions, 5_000),
                       catch(forall(action_possible(D, _, S), true), E, true),
                       set_prolog_flag(qgolog_max_actions, Old)),
    domain_unload(D),
    assertion(E = error(qgolog(too_many_actions(_, 5_000)), _)),
    message_text(E, Text),
    assertion(sub_string(Text, _, _, _, "qgolog_max_actions")).

test(long_but_correct_rule_runs) :-
    domain_from_clauses(long,
                        [ (big(N) :- numlist(1, 200_000, L), sum_list(L, N)),
                          prim_action(a), poss(a, big(20_000_100_000)) ],
                        D),
    initial_state(D, S),
    assertion(action_possible(D, a, S)),
    domain_unload(D).

:- end_tests(golog_language_safety).
