:- module(test_cli_hardening, []).

/*  Issue 13, the command line: every bad input gets one sentence and
    exit status 2, nothing silly is silently accepted, every sub-command
    has its help, and the results say what the chosen model believes.
    Run in-process (cli_capture), except the argument check of
    bin/qgolog, which runs before SWI-Prolog starts.  */

:- use_module(library(plunit)).
:- use_module(cli_capture).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- use_module(library(http/json)).

%   One line on stderr, starting "ERROR: ", holding Part; exit status 2.
refused(Argv, Part) :-
    cli_run(Argv, Status, _, Err),
    assertion(Status == 2),
    split_string(Err, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    assertion(Lines = [_]),
    Lines = [Line],
    assertion(sub_string(Line, 0, _, _, "ERROR: ")),
    assertion(sub_string(Line, _, _, _, Part)).

with_tmp_file(Text, File, Goal) :-
    setup_call_cleanup(tmp_file_stream(text, File, S),
                       ( write(S, Text), close(S), call(Goal) ),
                       delete_file(File)).

big_scale('{"name":"big","qualities":[{"name":"zero","min":0,"max":0},{"name":"small","min":1,"max":250000000},{"name":"medium","min":250000001,"max":500000000},{"name":"large","min":500000001,"max":750000000},{"name":"xl","min":750000001,"max":1000000000}]}').

huge_scale(beliefs, File) :-
    refused([beliefs, '--count', '3', '--scale', File],
            "its top count 1,000,000,000 is above the limit of 10,000").
huge_scale(solve, File) :-
    refused([solve, '--initial', '1,2', '--goal', 'S,S', '--scale', File],
            "above the limit of 10,000").
huge_scale(membership, File) :-
    tmp_file(fig, Out0),
    file_name_extension(Out0, svg, Out),
    refused([figure, membership, '--scale', File, '--out', Out],
            "above the limit of 10,000"),
    assertion(\+ exists_file(Out)).

broken_pipe(File, Out, Err) :-
    format(atom(Cmd), 'bin/qgolog beliefs --count 10000 --scale ~w | head -n 1 >/dev/null; echo "${PIPESTATUS[0]}"', [File]),
    process_create(path(bash), ['-c', Cmd],
                   [stdout(pipe(O)), stderr(pipe(E)), process(P)]),
    read_string(O, _, Out),
    read_string(E, _, Err),
    close(O), close(E),
    process_wait(P, _).

:- begin_tests(cli_hardening).

%   Refused when the file is read, before any table or plan is built.
test(huge_scale_refused, [forall(member(Cmd, [beliefs, solve, membership]))]) :-
    big_scale(Json),
    with_tmp_file(Json, File, huge_scale(Cmd, File)).

test(scale_at_limit_accepted) :-
    Json = '{"qualities":[{"name":"zero","min":0,"max":0},{"name":"small","min":1,"max":5000},{"name":"large","min":5001,"max":10000}]}',
    with_tmp_file(Json, File,
                  ( cli_run([solve, '--initial', '10000,0', '--goal', 'L,Z',
                             '--planner', optimal,
                             '--scale', File, '--format', json], Status, Out),
                    refused([solve, '--initial', '10000,0', '--goal', 'L,Z',
                             '--scale', File],
                            "The search planner (lexical-first) plans on scales up to a top count of 100, not 10000") )),
    assertion(Status == 0),
    atom_json_dict(Out, D, []),
    assertion(D.moves == 0).

test(duplicate_key_scenario) :-
    with_tmp_file('{"initial":[1,2],"initial":[3,4],"goal":["S","S"]}', File,
                  refused([solve, '--scenario', File],
                          "the key \"initial\" appears twice")).

test(duplicate_key_scale) :-
    with_tmp_file('{"name":"a","name":"b","qualities":[]}', File,
                  refused([beliefs, '--count', '1', '--scale', File],
                          "the key \"name\" appears twice")).

test(directory_as_file) :-
    tmp_file(dir, Dir),
    make_directory(Dir),
    call_cleanup(( refused([solve, '--scenario', Dir], "it is a directory, not a file"),
                   refused([beliefs, '--count', '1', '--scale', Dir], "it is a directory, not a file")
                 ),
                 delete_directory(Dir)).

test(device_as_file) :-
    refused([solve, '--scenario', '/dev/null'], "/dev/null: it is not a regular file"),
    refused([beliefs, '--count', '1', '--scale', '/dev/null'], "it is not a regular file").

test(missing_file_still_named) :-
    refused([solve, '--scenario', '/nonexistent/x.json'], "/nonexistent/x.json"),
    refused([beliefs, '--count', '1', '--scale', '/nonexistent/x.json'], "/nonexistent/x.json").

test(both_goal_flags) :-
    refused([solve, '--initial', '1,2', '--goal', 'S,S', '--goal-counts', '2,1'],
            "not both"),
    tmp_file(fig, Out0),
    file_name_extension(Out0, svg, Out),
    refused([figure, tree, '--initial', '1,2', '--goal', 'S,S', '--goal-counts', '2,1',
             '--out', Out],
            "not both").

test(prolog_number_syntax_is_no_count,
     [forall(member(Text, ['0x5', '5_000', '1.0e1', '0b11', '0''a', '-1', '+3', '1.5']))]) :-
    atomic_list_concat(['"', Text, '" is not a count'], Part),
    refused([solve, '--initial', Text, '--goal', 'S'], Part).

test(integer_flags_are_digits,
     [forall(member(Argv-Name,
                    [ [beliefs, '--count', '0x5']-count,
                      [beliefs, '--count=5_0']-count,
                      [solve, '--initial', '1,2', '--goal', 'S,S', '--max-nodes', '0x10']-'max-nodes',
                      [figure, tree, '--initial', '1', '--goal', 'S', '--depth', '0b1', '--out', '/tmp/qgolog-x.svg']-depth,
                      [experiment, granularity, '--columns', '1.0e0']-columns
                    ]))]) :-
    format(string(Part), "--~w: \"", [Name]),
    refused(Argv, Part),
    refused(Argv, "is not a whole number written with digits").

test(integer_flags_digits_accepted) :-
    cli_run([beliefs, '--count', '05', '--format', json], 0, Out),
    atom_json_dict(Out, D, []),
    assertion(D.name == "beliefs_5"),
    assertion(sub_string(D.caption, _, _, _, "5 blocks")).

%   The table of a 10,000-count scale is far larger than a pipe's
%   buffer, so the writer surely meets the closed pipe.
test(broken_pipe_is_quiet) :-
    Json = '{"qualities":[{"name":"zero","min":0,"max":0},{"name":"small","min":1,"max":5000},{"name":"large","min":5001,"max":10000}]}',
    with_tmp_file(Json, File, broken_pipe(File, Out, Err)),
    assertion(Err == ""),
    assertion(split_string(Out, "", "\n", ["141"])).


test(spaces_are_no_separator) :-
    refused([solve, '--initial', '5 3 0 7 10', '--goal', 'L,Z,S,S,L'],
            "\"5 3 0 7 10\" is not a count"),
    refused([solve, '--initial', '1,,2', '--goal', 'S,S,S'], "has an empty count").

test(counts_with_spaces_after_commas) :-
    cli_run([solve, '--initial', '7, 2, 0, 11, 6', '--goal', 'S,S,M,M,S',
             '--format', json], 0, Out),
    atom_json_dict(Out, D, []),
    assertion(D.initial == [7, 2, 0, 11, 6]).

test(scale_file_as_scenario) :-
    refused([solve, '--scenario', 'scales/paper.json'],
            "Scenario scales/paper.json: unknown key \"qualities\"").

test(scenario_without_initial) :-
    with_tmp_file('{"goal":["S","S"]}', File,
                  ( refused([solve, '--scenario', File], ": the initial is missing."),
                    cli_run([solve, '--scenario', File, '--initial', '1,2'], 0, _)
                  )).

test(online_unknown_procedure) :-
    refused([online, '--domain', 'domains/approach.pl', '--proc', nosuch],
            "The domain has no procedure nosuch.").

test(help_of_every_command,
     [forall(( member(Argv-Usage,
                      [ [figure, tree]-"usage: qgolog figure",
                        [figure, membership]-"usage: qgolog figure",
                        [experiment, success]-"usage: qgolog experiment",
                        [experiment, granularity]-"usage: qgolog experiment",
                        [solve, '--initial', '1']-"usage: qgolog solve",
                        [beliefs]-"usage: qgolog beliefs",
                        [paper]-"usage: qgolog paper",
                        [online]-"usage: qgolog online",
                        [run]-"usage: qgolog run",
                        [serve]-"usage: qgolog serve"
                      ]),
               member(Flag, ['--help', '-h'])
             ))]) :-
    append(Argv, [Flag], Args),
    cli_run(Args, Status, Out, Err),
    assertion(Status == 0),
    assertion(Err == ""),
    assertion(sub_string(Out, 0, _, _, Usage)),
    assertion(sub_string(Out, _, _, _, "--help, -h")).

test(help_word_with_command) :-
    cli_run([help, solve], 0, Out),
    assertion(sub_string(Out, 0, _, _, "usage: qgolog solve")),
    assertion(sub_string(Out, _, _, _, "--goal-counts=VALUE")),
    cli_run([help], 0, All),
    assertion(sub_string(All, _, _, _, "experiment")),
    refused([help, nosuch], "Unknown command \"nosuch\"").

test(help_flag_as_value_is_a_value) :-
    % --proc -h names a procedure "-h"; it is no help request.
    refused([run, 'domains/counter.pl', '--proc', '-h'], "no procedure -h").

%   The robust planner's plan for Table 5 succeeds with chance 1/4 only:
%   the probability model does not believe the goal reached.
test(probability_model_reached) :-
    cli_run([solve, '--scenario', 'scenarios/table5.json', '--planner', robust,
             '--format', json], 0, Out),
    atom_json_dict(Out, D, [value_string_as(atom)]),
    assertion(D.p_success =:= 0.25),
    assertion(D.p_success_exact == '1/4'),
    assertion(D.reached == false),
    cli_run([solve, '--scenario', 'scenarios/table5.json', '--planner', robust], 0, Text),
    assertion(\+ sub_string(Text, _, _, _, "The believed goal is reached")),
    assertion(\+ sub_string(Text, _, _, _, "1r4")),
    assertion(sub_string(Text, _, _, _, "Under the probability model the goal is not certain: probability of success 0.25 (exactly 1/4)")).

%   The paper's search planner reaches the paper model's goal, but the
%   interval model sees columns 3 and 4 end in medium, not small.
test(interval_model_search_plan) :-
    cli_run([solve, '--initial', '7,2,0,11,6', '--goal', 'M,S,S,S,S',
             '--model', interval, '--format', json], 0, Out),
    atom_json_dict(Out, D, [value_string_as(atom)]),
    assertion(D.reached == false),
    assertion(D.p_column == [0.75, 0.75, 0.0, 0.0, 0.75]),
    assertion(D.p_success =:= 0),
    cli_run([solve, '--initial', '7,2,0,11,6', '--goal', 'M,S,S,S,S',
             '--model', paper, '--format', json], 0, OutP),
    atom_json_dict(OutP, DP, [value_string_as(atom)]),
    assertion(DP.reached == true),
    assertion(\+ get_dict(p_success, DP, _)).

%   The robust planner under the paper model: the fraction, and no
%   claim of a "closest situation" the robust planner never looked for.
test(robust_planner_paper_model) :-
    cli_run([solve, '--scenario', 'scenarios/table5.json', '--planner', robust,
             '--model', paper, '--format', json], 0, Out),
    atom_json_dict(Out, D, [value_string_as(atom)]),
    assertion(D.p_success_exact == '1/4'),
    assertion(D.reached == false),
    cli_run([solve, '--scenario', 'scenarios/table5.json', '--planner', robust,
             '--model', paper], 0, Text),
    assertion(sub_string(Text, _, _, _, "0.25 (exactly 1/4)")),
    assertion(sub_string(Text, _, _, _, "The paper model does not believe the goal reached after this plan")),
    assertion(\+ sub_string(Text, _, _, _, "closest situation")).

test(certain_success_reached) :-
    cli_run([solve, '--initial', '5,3,0,7,10', '--goal', 'M,S,Z,M,L',
             '--model', probability, '--format', json], 0, Out),
    atom_json_dict(Out, D, [value_string_as(atom)]),
    assertion(D.p_success =:= 1),
    assertion(D.reached == true).

test(solve_title) :-
    cli_run([solve, '--scenario', 'scenarios/table3.json'], 0, Out),
    assertion(\+ sub_string(Out, _, _, _, "Table 1.")),
    assertion(sub_string(Out, 0, _, _, "Scenario solved by the search planner, run in the world.")),
    cli_run([solve, '--initial', '1,2', '--goal', 'S,S'], 0, Out0),
    assertion(sub_string(Out0, _, _, _, "Plan (search planner, paper model): (no moves)")).

test(granularity_header_spaced) :-
    cli_run([experiment, granularity, '--widths', '2,3', '--columns', '1',
             '--max', '6'], 0, Out, Err),
    assertion(sub_string(Out, _, _, _, "Width  Quals")),
    % not a terminal and a short run: no progress at all
    assertion(Err == "").

test(experiment_progress_when_asked) :-
    cli_run([experiment, granularity, '--widths', '2,3', '--columns', '1',
             '--max', '6', '--progress'], 0, _, Err),
    assertion(sub_string(Err, _, _, _, "experiment [####################] 100%")),
    assertion(\+ sub_string(Err, _, _, _, "\r")).

test(non_utf8_argument_checked_by_script) :-
    % The byte 0xFF is made by printf: a Prolog string would be sent as
    % the UTF-8 encoding of U+00FF, which is valid.
    process_create(path(bash), ['-c', 'bin/qgolog solve --initial "$(printf \'a\\377b\')" --goal S'],
                   [stderr(pipe(E)), stdout(null), process(P)]),
    read_string(E, _, Err),
    close(E),
    process_wait(P, exit(Status)),
    assertion(Status == 2),
    assertion(sub_string(Err, 0, _, _, "ERROR: Argument 3 (\"a?b\") is not valid UTF-8 text")).

%   Arithmetic errors of a domain file's own clauses: the file, the line
%   where the goal is found, never the engine's module names.
domain_text(counter_div, Text) :-
    read_file_to_string('domains/counter.pl', T0, []),
    replace_once(T0, "V is count + N).", "V is count + N / 0).", Text).
domain_text(static_div, "prim_fluent(x).\ninitially(x, 0).\nprim_action(a).\nlim(L) :- L is 1/0.\nposs(a, lim(_)).\nproc(main, [a]).\n").
domain_text(unknown_constant, "prim_fluent(x).\ninitially(x, 0).\nprim_action(a).\nposs(a, x < y).\nproc(main, [a]).\n").
domain_text(unbound, "prim_fluent(x).\ninitially(x, 0).\nprim_action(a).\nlim(L) :- L is Y + 1.\nposs(a, lim(_)).\nproc(main, [a]).\n").
domain_text(approach_div, Text) :-
    read_file_to_string('domains/approach.pl', T0, []),
    replace_once(T0, "touching) < 1).", "touching) < 1/0).", Text).

replace_once(T0, Old, New, T) :-
    sub_string(T0, B, _, A, Old),
    !,
    sub_string(T0, 0, B, _, Before),
    sub_string(T0, _, A, 0, After),
    string_concat(Before, New, T1),
    string_concat(T1, After, T).

with_domain(Kind, File, Goal) :-
    domain_text(Kind, Text),
    tmp_file(dom, F0),
    file_name_extension(F0, pl, File),
    setup_call_cleanup(open(File, write, S), write(S, Text), close(S)),
    call_cleanup(Goal, delete_file(File)).

test(domain_arithmetic_error_located) :-
    with_domain(counter_div, File,
                ( cli_run([run, File], Status, _, Err),
                  assertion(Status == 2),
                  format(string(Part), "ERROR: Domain file ~w, line 34: division by zero in V is count+N/0.", [File]),
                  assertion(sub_string(Err, 0, _, _, Part)),
                  assertion(\+ sub_string(Err, _, _, _, "golog_")) )).

test(domain_arithmetic_error_static_predicate) :-
    with_domain(static_div, File,
                ( format(string(Part), "Domain file ~w, line 4: division by zero in L is 1/0.", [File]),
                  refused([run, File], Part) )).

%   An unknown constant in a precondition, its goal lost on the way: the
%   clause with the constant in its arithmetic is named.
test(domain_arithmetic_error_unknown_constant) :-
    with_domain(unknown_constant, File,
                ( format(string(Part), "Domain file ~w, line 4: y is no number", [File]),
                  refused([run, File], Part) )).

%   Nothing in the file can be pointed at: the file alone, no module names.
test(domain_arithmetic_error_file_only) :-
    with_domain(unbound, File,
                ( format(string(Part), "Domain file ~w: a variable has no value while evaluating", [File]),
                  refused([run, File], Part),
                  cli_run([run, File], _, _, Err),
                  assertion(\+ sub_string(Err, _, _, _, "golog_")) )).

test(domain_arithmetic_error_online) :-
    with_domain(approach_div, File,
                ( format(string(Part), "Domain file ~w, line 51: division by zero in degree(distance(O),touching)<1/0.", [File]),
                  refused([online, '--domain', File], Part) )).

:- end_tests(cli_hardening).
