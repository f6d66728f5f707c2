:- module(test_golog_domain, []).

/*  Loading and validating domains: files and clause lists, both
    spellings of causal laws, side-by-side domains, and each bad input
    with its error term.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/search)).

counter_file(File) :-
    absolute_file_name(qgolog('domains/counter.pl'), File, [access(read)]).

%   with_domain_text(+Text, -File): File is a temporary domain file.
domain_text_file(Text, File) :-
    tmp_file_stream(text, File, Out),
    write(Out, Text),
    close(Out).

load_text(Text, Domain) :-
    domain_text_file(Text, File),
    setup_call_cleanup(true,
                       domain_load(File, Domain),
                       delete_file(File)).

:- begin_tests(golog_domain_load).

test(counter_loads) :-
    counter_file(File),
    domain_load(File, D),
    domain_fluents(D, Fluents),
    assertion(Fluents == [count, lamp_on]),
    domain_actions(D, Actions),
    assertion(Actions == [add(1), add(2), add(3), switch_on, switch_off]),
    initial_state(D, S),
    state_pairs(S, Pairs),
    assertion(Pairs == [count-0, lamp_on-false]),
    domain_unload(D).

test(module_not_user) :-
    counter_file(File),
    domain_load(File, D),
    assertion(D \== user),
    assertion(\+ current_predicate(user:prim_action/1)),
    assertion(D:step(2)),
    domain_unload(D).

test(two_domains_side_by_side) :-
    counter_file(File),
    domain_load(File, D1),
    domain_from_clauses(other,
                        [ prim_action(tick), poss(tick, true),
                          prim_fluent(count), initially(count, 100),
                          causes_val(tick, count, V, V is count - 1) ],
                        D2),
    assertion(D1 \== D2),
    search_program(D1, [add(3)], [], found(_, S1, _)),
    search_program(D2, [tick], [], found(_, S2, _)),
    state_value(S1, count, C1),
    state_value(S2, count, C2),
    assertion(C1 == 3),
    assertion(C2 == 99),
    domain_load(File, D3),
    assertion(D3 \== D1),
    maplist(domain_unload, [D1, D2, D3]).

test(both_spellings) :-
    domain_from_clauses(spell,
                        [ prim_action(a), poss(a, true),
                          prim_fluent(f), prim_fluent(g),
                          initially(f, 0), initially(g, 0),
                          causal_val(a, f, 1, true),
                          causes_val(a, g, 2, true) ],
                        D),
    initial_state(D, S0),
    state_after(D, a, S0, S),
    state_pairs(S, Pairs),
    assertion(Pairs == [f-1, g-2]),
    domain_unload(D).

test(causes_true_false) :-
    domain_from_clauses(rel,
                        [ prim_action(on), prim_action(off),
                          poss(on, true), poss(off, true),
                          rel_fluent(lit), initially(lit, false),
                          causes_true(on, lit, true),
                          causes_false(off, lit, true) ],
                        D),
    initial_state(D, S0),
    state_after(D, on, S0, S1),
    state_value(S1, lit, V1),
    state_after(D, off, S1, S2),
    state_value(S2, lit, V2),
    assertion(V1-V2 == true-false),
    domain_unload(D).

test(paper_rule_form_poss) :-
    domain_from_clauses(pp,
                        [ (col(N) :- N=1 ; N=2),
                          (prim_action(take(X)) :- col(X)),
                          (prim_fluent(n(X)) :- col(X)),
                          initially(n(1), 1), initially(n(2), 0),
                          (poss(take(X)) :- neg(n(X) = 0)) ],
                        D),
    initial_state(D, S),
    findall(A, action_possible(D, A, S), As),
    assertion(As == [take(1)]),
    domain_unload(D).

test(initially_rule_and_statics) :-
    domain_from_clauses(ir,
                        [ (col(N) :- between(1, 3, N)),
                          (prim_fluent(h(N)) :- col(N)),
                          (initially(h(N), V) :- col(N), V is N * 10),
                          prim_action(noop), poss(noop, true) ],
                        D),
    initial_state(D, S),
    state_pairs(S, Pairs),
    assertion(Pairs == [h(1)-10, h(2)-20, h(3)-30]),
    domain_unload(D).

test(senses_and_exog_kept) :-
    domain_from_clauses(sx,
                        [ prim_action(look), poss(look, true),
                          prim_fluent(seen), initially(seen, nothing),
                          senses(look, seen), exog_action(bump) ],
                        D),
    assertion(domain_senses(D, look, seen)),
    assertion(domain_exog_action(D, bump)),
    domain_unload(D).

%   A domain built for one goal leaves no module behind, whether the
%   goal succeeds, fails or raises.
tick_clauses([prim_action(tick), poss(tick, true),
              prim_fluent(count), initially(count, 0),
              causes_val(tick, count, V, V is count + 1)]).

test(with_domain_leaves_no_module, Left == []) :-
    tick_clauses(Cs),
    with_domain_from_clauses(w, Cs, D1,
                             search_program(D1, [tick], [], found(_, _, _))),
    assertion(\+ with_domain_from_clauses(w, Cs, _, fail)),
    catch(with_domain_from_clauses(w, Cs, D3, throw(stop(D3))), stop(D3b), true),
    assertion(atom(D3b)),
    catch(with_domain_from_clauses(w, [poss(jump, true)], _, true), _, true),
    include(current_module, [D1, D3b], Left).

test(discontiguous_directive_accepted) :-
    load_text(":- discontiguous poss/2.\nprim_action(a).\nposs(a, true).\n", D),
    assertion(domain_actions(D, [a])),
    domain_unload(D).

:- end_tests(golog_domain_load).

:- begin_tests(golog_domain_errors).

test(syntax_error, error(qgolog(at(src(_, 3), syntax_error(_))))) :-
    load_text("prim_action(a).\nposs(a, true).\nfoo(.\n", _).

test(syntax_error_message) :-
    catch(load_text("prim_action(a).\nfoo(.\n", _), E, true),
    message_text(E, Text),
    assertion(sub_string(Text, _, _, _, ":2: syntax error")).

test(directive_rejected, error(qgolog(at(src(_, 2), directive(initialization(_)))))) :-
    load_text("prim_action(a).\n:- initialization(halt).\n", _).

test(shell_not_called, error(qgolog(at(src(_, 1), refused(shell(_, _)))))) :-
    load_text("prim_action(a) :- shell('touch /tmp/qgolog_pwned').\n", _),
    assertion(\+ exists_file('/tmp/qgolog_pwned')).

test(undeclared_action, error(qgolog(at(src(clauses(t), 3), undeclared_action(jump))))) :-
    domain_from_clauses(t, [prim_action(a), poss(a, true), poss(jump, true)], _).

test(undeclared_fluent, error(qgolog(at(src(clauses(t), 4), undeclared_fluent(g))))) :-
    domain_from_clauses(t, [prim_action(a), poss(a, true), prim_fluent(f),
                            causes_val(a, g, 1, true), initially(f, 0)], _).

test(undeclared_fluent_in_condition,
     error(qgolog(at(src(clauses(t), 2), unknown_condition(doen/0))))) :-
    domain_from_clauses(t, [prim_action(a), poss(a, doen)], _).

%   A faulty procedure is noted when loading (the domain stays) and is
%   an error only when it is run.
test(missing_procedure_noted_then_raised) :-
    domain_from_clauses(t, [prim_action(a), poss(a, true),
                            proc(main, [a, helper(3)]), proc(ok, [a])], D),
    domain_notes(D, Notes),
    assertion(Notes == [note(src(clauses(t), 3),
                             missing_procedure(helper/1, proc(main/0)))]),
    search_program(D, ok, [], R),
    assertion(R = found([a], _, _)),
    catch(search_program(D, main, [], _), E, true),
    assertion(E = error(qgolog(at(src(clauses(t), 3),
                                  missing_procedure(helper/1, proc(main/0)))), _)),
    domain_unload(D).

test(unknown_construct_noted) :-
    domain_from_clauses(t, [prim_action(a), poss(a, true),
                            proc(main, [a, while(true)])], D),
    domain_notes(D, Notes),
    assertion(Notes = [note(src(clauses(t), 3), unknown_construct(while(true)))]),
    domain_unload(D).

%   A body calling a predicate the file does not define (one an IndiGolog
%   main file would declare dynamic) is noted; the predicate has no
%   solutions.
test(undefined_body_predicate_noted) :-
    domain_from_clauses(t, [ (prim_action(a) :- chosen(a)), prim_action(b),
                             poss(a, true), poss(b, true) ], D),
    domain_notes(D, Notes),
    assertion(Notes == [note(src(clauses(t), 1), undefined_predicate(chosen/1))]),
    assertion(\+ domain_action(D, a)),
    assertion(domain_actions(D, [b])),
    domain_unload(D).

test(condition_procedure_not_noted) :-
    domain_from_clauses(t, [prim_action(a), poss(a, true), prim_fluent(f),
                            initially(f, 1), proc(small(N), f < N)], D),
    domain_notes(D, Notes),
    assertion(Notes == []),
    domain_unload(D).

%   A fluent without an initial value is unknown (IndiGolog: no value).
test(no_initial_value_is_unknown) :-
    domain_from_clauses(t, [ (col(N) :- N = 1 ; N = 2),
                             (prim_fluent(h(N)) :- col(N)),
                             initially(h(1), 0),
                             prim_action(a), poss(a, true) ], D),
    initial_state(D, S),
    assertion(state_value(S, h(1), 0)),
    assertion(\+ state_value(S, h(2), _)),
    state_pairs(S, Pairs),
    assertion(Pairs == [h(1)-0]),
    domain_unload(D).

%   An action without poss/2 is never possible (IndiGolog's trans fails).
test(no_precondition_never_possible) :-
    domain_from_clauses(t, [prim_action(a), prim_action(b), poss(b, true)], D),
    initial_state(D, S),
    findall(A, action_possible(D, A, S), As),
    assertion(As == [b]),
    domain_unload(D).

test(no_file, error(qgolog(no_domain_file('/nonexistent/x.pl')))) :-
    domain_load('/nonexistent/x.pl', _).

test(every_error_one_sentence, forall(bad_clauses(Clauses))) :-
    catch(domain_from_clauses(t, Clauses, _), E, true),
    assertion(nonvar(E)),
    message_text(E, Text),
    assertion(\+ sub_string(Text, _, _, _, "Unknown message")),
    assertion(\+ sub_string(Text, _, _, _, "\n")).

bad_clauses([prim_action(a), poss(jump, true)]).
bad_clauses([prim_action(a), poss(a, true), prim_fluent(f), causes_val(a, g, 1, true)]).
bad_clauses([prim_action(a), poss(a, nofluent)]).
bad_clauses([(prim_action(a) :- shell(ls))]).
bad_clauses([(prim_action(a) :- call(_))]).
bad_clauses([(prim_action(a) :- assertz(user:x))]).
bad_clauses([(prim_action(a) :- open('/etc/passwd', read, _))]).
bad_clauses([prim_action(a), poss(a, shell(ls))]).
bad_clauses([prim_action(a), poss(a, true), (:- initialization(main))]).
bad_clauses([prim_action(a), poss(a, all(X, X > 1))]).
bad_clauses([prim_action(a), poss(a, some((X, nosort), X > 1))]).
bad_clauses([prim_action(a), poss(a, know(nofluent))]).
bad_clauses([prim_fluent(f), initially(f, _), prim_action(a), poss(a, true)]).
bad_clauses([rel_fluent(f), prim_fluent(f), prim_action(a), poss(a, true)]).
bad_clauses([prim_action(a), poss(a, true), '$golog_x'(1)]).

:- end_tests(golog_domain_errors).

message_text(E, Text) :-
    once(phrase(prolog:message(E), Lines)),
    with_output_to(string(Text0),
                   print_message_lines(current_output, '', Lines)),
    split_string(Text0, "", "\n", [Text]).
