:- module(test_golog_cli, []).

/*  qgolog run: text and JSON output, exit codes, messages on stderr.
*/

:- use_module(library(plunit)).
:- use_module(bin_support).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/cli/qgolog)).

counter_file(File) :-
    absolute_file_name(qgolog('domains/counter.pl'), File, [access(read)]).

%   main_output(+Argv, -Out, -Status): run in this process, stdout captured.
main_output(Argv, Out, Status) :-
    with_output_to(string(Out), qgolog_main(Argv, Status)).

:- begin_tests(golog_cli).

test(text_one_action_per_line) :-
    counter_file(File),
    main_output([run, File, '--proc', main], Out, Status),
    assertion(Status == 0),
    assertion(Out == "add(2)\nadd(3)\nadd(3)\nswitch_on\n").

test(default_proc_is_main) :-
    counter_file(File),
    main_output([run, File], Out, 0),
    assertion(Out == "add(2)\nadd(3)\nadd(3)\nswitch_on\n").

test(proc_with_arguments) :-
    counter_file(File),
    main_output([run, File, '--offline', '--proc', 'reach(7)'], Out, 0),
    assertion(Out == "add(1)\nadd(3)\nadd(3)\n").

test(json_actions_and_final) :-
    counter_file(File),
    main_output([run, File, '--format', json], Out, 0),
    atom_json_dict(Out, Dict, []),
    assertion(Dict.actions == ["add(2)", "add(3)", "add(3)", "switch_on"]),
    assertion(Dict.final.count == 8),
    assertion(Dict.final.lamp_on == true).

test(json_rationals_as_floats) :-
    tmp_file_stream(text, File, S),
    format(S, "prim_action(a).~nposs(a, true).~nprim_fluent(p).~nprim_fluent(large(1)).~n", []),
    format(S, "initially(p, 1r4).~ninitially(large(1), 0.5).~nproc(main, a).~n", []),
    close(S),
    main_output([run, File, '--format', json], Out, St),
    delete_file(File),
    assertion(St == 0),
    atom_json_dict(Out, Dict, []),
    assertion(Dict.final.p == 0.25),
    assertion(get_dict('large(1)', Dict.final, 0.5)).

test(offline_no_execution_exit_1) :-
    counter_file(File),
    bin_run([run, File, '--offline', '--proc', 'reach(20)'], Out, Err, Status),
    assertion(Status == 1),
    assertion(Out == ""),
    assertion(sub_string(Err, _, _, _, "no execution")).

%   Online, the program commits to add(1) (main's star may end after one
%   step), the test count = 7 fails: what was executed, then no execution.
test(online_stuck_exit_1) :-
    counter_file(File),
    bin_run([run, File, '--proc', 'reach(7)'], Out, Err, Status),
    assertion(Status == 1),
    assertion(Out == "add(1)\n"),
    assertion(sub_string(Err, _, _, _, "no execution")).

test(online_search_constructs) :-
    counter_file(File),
    main_output([run, File, '--proc', 'reach_dfs(7)'], Out1, 0),
    main_output([run, File, '--proc', 'reach_shortest(7)'], Out2, 0),
    assertion(Out1 == "add(1)\nadd(1)\nadd(1)\nadd(1)\nadd(1)\nadd(1)\nadd(1)\n"),
    assertion(Out2 == "add(1)\nadd(3)\nadd(3)\n").

test(bound_reached_exit_1) :-
    counter_file(File),
    bin_run([run, File, '--offline', '--proc', 'reach(20)', '--max-nodes', '3'], _, Err, Status),
    assertion(Status == 1),
    assertion(sub_string(Err, _, _, _, "bound reached (max_nodes 3)")).

test(search_bound_names_the_flag) :-
    counter_file(File),
    bin_run([run, File, '--proc', 'reach_shortest(20)', '--max-nodes', '3'], _, Err, Status),
    assertion(Status == 1),
    assertion(sub_string(Err, _, _, _, "shortest search stopped after visiting 3 configurations")),
    assertion(sub_string(Err, _, _, _, "--max-nodes")).

test(max_depth_flag) :-
    counter_file(File),
    bin_run([run, File, '--offline', '--max-depth', '2'], _, Err, Status),
    assertion(Status == 1),
    assertion(sub_string(Err, _, _, _, "bound reached (max_depth 2)")).

test(bad_domain_file_exit_2) :-
    tmp_file_stream(text, File, S),
    format(S, "prim_action(a).~nposs(a, true).~nproc(main, [a,).~n", []),
    close(S),
    bin_run([run, File], _, Err, Status),
    delete_file(File),
    assertion(Status == 2),
    file_base_name(File, Base),
    assertion(sub_string(Err, _, _, _, Base)),
    assertion(sub_string(Err, _, _, _, ":3: syntax error")),
    assertion(\+ sub_string(Err, _, _, _, "Unknown message")).

test(undeclared_fluent_exit_2) :-
    tmp_file_stream(text, File, S),
    format(S, "prim_action(a).~nposs(a, true).~ncauses_val(a, nope, 1, true).~nproc(main, a).~n", []),
    close(S),
    bin_run([run, File], _, Err, Status),
    delete_file(File),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, ":3: nope is not a declared fluent.")).

test(unknown_procedure_exit_2) :-
    counter_file(File),
    bin_run([run, File, '--proc', nope], _, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "no procedure nope")).

test(bad_flag_exit_2) :-
    counter_file(File),
    bin_run([run, File, '--format', xml], _, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "xml")).

test(missing_file_exit_2) :-
    bin_run([run, '/nonexistent/domain.pl'], _, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "Cannot read the domain file /nonexistent/domain.pl.")).

%   tmp_domain(+Text, -File): a domain file of Text.
tmp_text_file(Text, File) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S).

sensing_domain("prim_action(say(X)) :- member(X, [\"hello world\", done]).
poss(say(_), true).
prim_action(a). poss(a, true). prim_action(b). poss(b, true).
prim_action(check). poss(check, true).
prim_fluent(light). initially(light, off). senses(check, light).
prim_action(bump). poss(bump, false). exog_action(bump).
causes_val(bump, light, on, true).
proc(main, [say(\"hello world\"), check, if(light = on, a, b)]).
proc(ex, [a, if(light = on, a, b)]).
proc(ints, prioritized_interrupts([interrupt(light = off, [a, check])])).
").

test(sensing_file_with_and_without_stops) :-
    sensing_domain(T),
    tmp_text_file(T, File),
    tmp_text_file("% outcomes\non.\n", S1),
    tmp_text_file("off\n", S2),
    main_output([run, File, '--sensing', S1], Out1, St1),
    main_output([run, File, '--sensing', S2], Out2, St2),
    maplist(delete_file, [File, S1, S2]),
    assertion(St1-Out1 == 0-"say(hello world)\ncheck\na\n"),
    assertion(St2-Out2 == 0-"say(hello world)\ncheck\nb\n").

test(missing_outcome_exit_2) :-
    sensing_domain(T),
    tmp_text_file(T, File),
    bin_run([run, File], Out, Err, Status),
    delete_file(File),
    assertion(Status == 2),
    assertion(Out == "say(hello world)\n"),
    assertion(sub_string(Err, _, _, _, "The sensing action check needs an outcome")).

test(exog_file) :-
    sensing_domain(T),
    tmp_text_file(T, File),
    tmp_text_file("after(1, bump).\n", E),
    main_output([run, File, '--proc', ex], Out1, 0),
    main_output([run, File, '--proc', ex, '--exog', E], Out2, 0),
    maplist(delete_file, [File, E]),
    assertion(Out1 == "a\nb\n"),
    assertion(Out2 == "a\na\n").

%   --vanilla prints start_interrupts and stop_interrupts (IndiGolog's
%   indigolog_plain.pl does them as actions); main does not.
test(vanilla_interrupts) :-
    sensing_domain(T),
    tmp_text_file(T, File),
    tmp_text_file("off\non\n", S),
    main_output([run, File, '--proc', ints, '--sensing', S], Out1, 0),
    main_output([run, File, '--proc', ints, '--sensing', S, '--vanilla'], Out2, 0),
    maplist(delete_file, [File, S]),
    assertion(Out1 == "a\ncheck\na\ncheck\n"),
    assertion(Out2 == "start_interrupts\na\ncheck\na\ncheck\nstop_interrupts\n").

:- end_tests(golog_cli).
