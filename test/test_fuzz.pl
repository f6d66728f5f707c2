:- module(test_fuzz, []).

/*  Fuzz tests: thousands of random and malformed inputs, seeded, thrown at
    the front ends.  Every input must get a valid answer or one clean
    sentence of error: no crash, no hang (each case runs under a time
    limit far above what it needs, so that only a real hang reaches it,
    never a slow or busy machine), no stack trace, no raw exception term,
    never an HTTP 500.

    - scenario JSON files (mutations of scenarios/table*.json and random
      JSON, truncated texts, bad bytes) through `qgolog solve --scenario`;
    - random flag lists for paper, beliefs, solve, run, figure, experiment;
    - random domain files through `qgolog run`, none of whose code may run
      (a marker file a directive or a body would create must not appear);
    - the HTTP API: random bodies, query strings and routes.

    Commands run in-process through qgolog_main/2 with stdout and stderr
    captured.  Failing cases are collected and the first ones printed, so a
    failure names its input.  The count of cases per kind goes to stderr.

    `./dev test` draws a seeded sample of each kind of case; `./dev test
    --full` all of them (the same seeds, so the sample is their start).
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(time)).
:- use_module(library(filesex)).
:- use_module(library(readutil)).
:- use_module(library(utf8)).
:- use_module(library(uri)).
:- use_module(library(http/json)).
:- use_module(library(http/http_open)).
:- use_module(library(qgolog/cli/qgolog)).
:- use_module(library(qgolog/web/server)).
:- use_module(tier).

:- dynamic fuzz_dir/1, fuzz_port/1.

%   Seconds a command may take before it counts as a hang: about a
%   hundred times what the slowest case needs.
case_time_limit(120).

top_dir(Top) :-
    module_property(test_fuzz, file(File)),
    file_directory_name(File, TestDir),
    file_directory_name(TestDir, Top).

top_file(Rel, File) :-
    top_dir(Top),
    directory_file_path(Top, Rel, File).

make_fuzz_dir :-
    tmp_file(qgolog_fuzz, Dir),
    make_directory(Dir),
    retractall(fuzz_dir(_)),
    assertz(fuzz_dir(Dir)).

remove_fuzz_dir :-
    (   retract(fuzz_dir(Dir))
    ->  catch(delete_directory_and_contents(Dir), _, true)
    ;   true
    ).

tmp_path(Name, Path) :-
    fuzz_dir(Dir),
    directory_file_path(Dir, Name, Path).

report_count(Kind, N) :-
    format(user_error, "~nfuzz: ~D ~w cases~n", [N, Kind]).

%   run_cases(+Kind, +N, :Case): run call(Case, I, Outcome) for I in 1..N,
%   collect the outcomes other than `ok`, print the first ones; true if
%   none.
:- meta_predicate run_cases(+, +, 2).
run_cases(Kind, N, Case) :-
    findall(Bad,
            ( between(1, N, I),
              note_input(''),
              once(call(Case, I, Outcome)),
              Outcome \== ok,
              Bad = Outcome ),
            Bads),
    report_count(Kind, N),
    length(Bads, NBad),
    (   NBad > 0
    ->  format(user_error, "fuzz: ~D bad ~w cases; the first ones:~n", [NBad, Kind]),
        forall(( nth1(J, Bads, B), J =< 8 ),
               format(user_error, "  ~q~n", [B]))
    ;   true
    ),
    NBad =:= 0.

                 /*******************************
                 *     RUNNING THE COMMAND LINE *
                 *******************************/

%   cli_run(+Argv, -Status, -Out, -Err, -Seconds): run qgolog in-process
%   with stdout and stderr captured, under the case time limit (a hang
%   ends with Status = exception(time_limit_exceeded)).  Seconds is the
%   wall time it took, for information only: no test asserts it.
cli_run(Argv, Status, Out, Err, Seconds) :-
    case_time_limit(Limit),
    new_memory_file(MF),
    stream_property(OldErr, alias(user_error)),
    get_time(T0),
    setup_call_cleanup(
        open_memory_file(MF, write, ErrStream, [encoding(utf8)]),
        setup_call_cleanup(
            set_stream(ErrStream, alias(user_error)),
            with_output_to(string(Out),
                           catch(call_with_time_limit(Limit, qgolog_main(Argv, Status0)),
                                 E, Status0 = exception(E))),
            set_stream(OldErr, alias(user_error))),
        close(ErrStream)),
    get_time(T1),
    Seconds is T1 - T0,
    memory_file_to_string(MF, Err),
    free_memory_file(MF),
    Status = Status0.

%   cli_case(+Argv, :OkCheck, -Outcome): ok, or bad(Why, Argv, Err).
%   Status 0 and 1 need a stderr without errors (and OkCheck on stdout
%   for 0); status 2 exactly one clean ERROR line.
:- meta_predicate cli_case(+, 1, -), cli_case(+, 1, -, -, -).
cli_case(Argv, OkCheck, Outcome) :-
    cli_case(Argv, OkCheck, Outcome, _, _).

%   cli_case(+Argv, :OkCheck, -Outcome, -Status, -Err): the same, and the
%   run's status and error output.
cli_case(Argv, OkCheck, Outcome, Status, Err) :-
    (   nb_current(fuzz_input, Input0)
    ->  true
    ;   Input0 = ""
    ),
    format(string(ArgText), '~q', [Argv]),
    string_concat(Input0, ArgText, Input),
    b_setval(fuzz_input, Input),
    cli_run(Argv, Status, Out, Err, _Seconds),
    (   \+ integer(Status)
    ->  Outcome = bad(Status, Argv, Err)
    ;   cli_status_problem(Status, Out, Err, OkCheck, Why)
    ->  Outcome = bad(Why, Argv, Err)
    ;   Outcome = ok
    ).

cli_status_problem(Status, _, _, _, status(Status)) :-
    \+ memberchk(Status, [0, 1, 2]).
cli_status_problem(_, _, Err, _, raw(Sign)) :-
    split_string(Err, "\n", "\r", Lines),
    member(Line, Lines),
    raw_sign(Line, Sign),
    \+ input_has(Sign).
cli_status_problem(_, _, Err, _, warning(Line)) :-
    split_string(Err, "\n", "\r", Lines),
    member(Line, Lines),
    sub_string(Line, _, _, _, "Warning:"),
    \+ domain_note_line(Line).

cli_status_problem(Status, _, Err, _, error_lines(N)) :-
    error_lines(Err, Lines),
    length(Lines, N),
    (   Status =:= 2
    ->  N =\= 1
    ;   N =\= 0
    ).
cli_status_problem(0, Out, _, OkCheck, bad_output) :-
    \+ catch(call(OkCheck, Out), _, fail).

%   The loader's own notes (issue 10: an ignored interface clause, a
%   faulty procedure kept in the domain) are one warning sentence naming
%   the file and line: "Warning: FILE:LINE: Sentence."
domain_note_line(Line) :-
    sub_string(Line, 0, _, _, "Warning: "),
    sub_string(Line, B, _, A, ".pl:"),
    sub_string(Line, _, A, 0, Rest),
    split_string(Rest, ":", "", [Digits|_]),
    Digits \== "",
    number_string(_, Digits),
    B > 9,
    sub_string(Line, _, 1, 0, ".").

error_lines(Err, Lines) :-
    split_string(Err, "\n", "\r", All),
    include([L]>>sub_string(L, 0, _, _, "ERROR"), All, Lines).

%   The input of the case: a sign of a raw message (a ~, a variable
%   name) that the input holds itself may be quoted back.
note_input(Text) :-
    format(string(S), '~w', [Text]),
    b_setval(fuzz_input, S).

input_has("catch/3") :-
    nb_current(fuzz_input, Input),
    sub_string(Input, _, _, _, "catch("),
    !.
input_has(Sign) :-
    nb_current(fuzz_input, Input),
    (   string(Sign)
    ->  sub_string(Input, _, _, _, Sign)
    ;   raw_sign(Input, Sign)
    ).

%!  raw_sign(+Text, -Sign) is semidet.
%
%   Text shows a sign of a raw exception or a stack trace.

raw_sign(Text, Sign) :-
    raw_substring(Sign),
    sub_string(Text, _, _, _, Sign),
    !.
raw_sign(Text, variable) :-
    string_codes(Text, Codes),
    append(_, [P, 0'_, D|_], Codes),
    code_type(D, digit),
    \+ code_type(P, csym),
    !.
raw_sign(Text, predicate_context) :-
    % "open/4: ..." or "atom_length/2: ..." the context of a builtin
    string_codes(Text, Codes),
    append(_, [L1, L2, 0'/, D, 0':, 0' |_], Codes),
    code_type(D, digit),
    code_type(L1, csymf),
    code_type(L2, csymf),
    !.

raw_substring("Unknown procedure").
raw_substring("Stack").
raw_substring("~").
raw_substring("goal (").
raw_substring("catch/3").
raw_substring("error(").
raw_substring("In:").
raw_substring("Unhandled").
raw_substring("exception").
raw_substring("Arithmetic:").
raw_substring("Time limit").
raw_substring("<stream>").
raw_substring("'$").
raw_substring("No permission").

%   A one-sentence error text for the web API: one line, clean, ends with
%   a full stop.
clean_sentence(Msg) :-
    atom_string(Msg, S),
    string_length(S, L),
    L > 10,
    \+ sub_string(S, _, _, _, "\n"),
    \+ ( raw_sign(S, Sign), \+ input_has(Sign) ),
    sub_string(S, _, 1, 0, Last),
    memberchk(Last, [".", ")"]).

                 /*******************************
                 *         RANDOM PIECES        *
                 *******************************/

pick(List, X) :-
    random_member(X, List).

chance(P) :-
    random(R),
    R < P.

random_count(C) :-
    random_between(0, 12, C).

weird_number(N) :-
    pick([-1, -7, 13, 100, 1000000, 123456789012345678901234567890,
          1.5, 0.0, -0.5, 1.0e10, 3.0], N).

quality_text(Q) :-
    pick([zero, small, medium, large, z, s, m, l, 'Z', 'S', 'M', 'L', 'Large',
          'SMALL', huge, tiny, '', ' ', 'q', 'sm', 'zer0', 'größer', '1', 'null',
          'true', 'small,large', '\'', '"', '~w', '%s'], Q).

random_string(S) :-
    random_between(0, 12, Len),
    length(Codes, Len),
    maplist([C]>>( random_between(1, 5, K),
                   (   K =:= 1
                   ->  random_between(0x20, 0x7e, C)
                   ;   K =:= 2
                   ->  random_between(0x80, 0x3ff, C)
                   ;   random_between(0'a, 0'z, C)
                   ) ), Codes),
    string_codes(S, Codes).

%   random_json(+Depth, -Value): any JSON value (dicts, lists, strings as
%   strings, null/true/false as atoms).
random_json(Depth, V) :-
    (   Depth =< 0
    ->  random_between(1, 6, K)
    ;   random_between(1, 9, K)
    ),
    random_json(K, Depth, V).

random_json(1, _, V) :- random_count(V).
random_json(2, _, V) :- weird_number(V).
random_json(3, _, V) :- quality_text(Q), atom_string(Q, V).
random_json(4, _, V) :- random_string(V).
random_json(5, _, V) :- pick([null, true, false], V).
random_json(6, _, V) :- random_between(-3, 20, V).
random_json(7, D, V) :-
    D1 is D - 1,
    random_between(0, 6, N),
    length(V, N),
    maplist(random_json(D1), V).
random_json(8, D, V) :-
    D1 is D - 1,
    random_between(0, 4, N),
    length(Keys, N),
    maplist([K]>>( random_key(K) ), Keys),
    sort(Keys, Unique),
    maplist({D1}/[K, K-X]>>random_json(D1, X), Unique, Pairs),
    dict_pairs(V, _, Pairs).
random_json(9, D, V) :-
    D1 is D - 1,
    random_json(D1, V0),
    random_between(1, 40, Deep),
    length(Wraps, Deep),
    foldl([_, X0, [X0]]>>true, Wraps, V0, V).

random_key(K) :-
    pick([initial, goal, goal_counts, scale, planner, model, trace, prior,
          name, description, noise, seed, qualities, min, max, foo, '',
          'Initial', 'goal ', 'ключ'], K).

                 /*******************************
                 *     SCENARIO FILES (solve)   *
                 *******************************/

base_scenario(D) :-
    pick(['scenarios/table3.json', 'scenarios/table4.json', 'scenarios/table5.json'], Rel),
    top_file(Rel, File),
    setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                       json_read_dict(In, D, [value_string_as(string)]),
                       close(In)).

random_scenario(D) :-
    random_between(1, 10, K),
    (   K =< 7
    ->  base_scenario(D00),
        first_columns(D00, D0),
        random_between(1, 3, N),
        numlist(1, N, Is),
        foldl([_, X0, X]>>mutate_scenario(X0, X), Is, D0, D)
    ;   K =< 9
    ->  random_small_scenario(D)
    ;   random_json(3, D)
    ).

random_small_scenario(D) :-
    random_between(1, 3, N),
    length(I, N),
    maplist(random_count, I),
    length(G, N),
    maplist([Q]>>( pick([zero, small, medium, large, z, s, m, l], A), atom_string(A, Q) ), G),
    D = _{initial:I, goal:G}.

%   At most 3 columns: the planners can take a minute on some 5-column
%   goals (reported; see the commit message).
first_columns(D0, D) :-
    random_between(1, 3, N),
    foldl({N}/[K, X0, X]>>( get_dict(K, X0, L0), length(P, N), append(P, _, L0)
                          ->  put_dict(K, X0, P, X)
                          ;   X = X0 ), [initial, goal], D0, D).

mutate_scenario(D0, D) :-
    random_between(1, 11, K),
    mutate_scenario(K, D0, D).

mutate_scenario(1, D0, D) :-            % a key gets any value
    random_key(K),
    random_json(2, V),
    put_dict(K, D0, V, D).
mutate_scenario(2, D0, D) :-            % a key disappears
    dict_pairs(D0, T, Pairs0),
    (   Pairs0 == []
    ->  D = D0
    ;   random_select(_, Pairs0, Pairs),
        dict_pairs(D, T, Pairs)
    ).
mutate_scenario(3, D0, D) :-            % one count changes
    list_entry_mutation(initial, [V]>>(chance(0.5) -> weird_number(V) ; random_json(1, V)), D0, D).
mutate_scenario(4, D0, D) :-            % one goal quality changes
    list_entry_mutation(goal, [V]>>(quality_text(Q), atom_string(Q, V)), D0, D).
mutate_scenario(5, D0, D) :-            % a list gets shorter or longer
    pick([initial, goal], K),
    (   get_dict(K, D0, L0), is_list(L0)
    ->  (   chance(0.5), L0 = [_|L]
        ->  true
        ;   L0 = [X|_]
        ->  L = [X|L0]
        ;   L = [1]
        ),
        put_dict(K, D0, L, D)
    ;   D = D0
    ).
mutate_scenario(6, D0, D) :-            % goal counts instead of the goal
    (   get_dict(initial, D0, I), is_list(I)
    ->  length(I, N),
        length(GC, N),
        maplist([C]>>(chance(0.9) -> random_count(C) ; weird_number(C)), GC),
        (   chance(0.7),
            del_dict(goal, D0, _, D1)
        ->  true
        ;   D1 = D0
        ),
        put_dict(goal_counts, D1, GC, D)
    ;   D = D0
    ).
mutate_scenario(7, D0, D) :-            % a scale object, maybe broken
    random_scale(S),
    put_dict(scale, D0, S, D).
mutate_scenario(8, D0, D) :-            % a scale file path
    pick(["../scales/width3.json", "../scales/fine.json", "nosuch.json", "",
          "/", "../scales", "../README.md", "../scenarios/table3.json"], P),
    put_dict(scale, D0, P, D).
mutate_scenario(9, D0, D) :-
    pick([planner-"search", planner-"optimal", planner-"robust", planner-"nope",
          model-"interval", model-"probability", model-"paper", model-"x",
          trace-true, trace-false, trace-"yes", name-"a name"], K-V),
    put_dict(K, D0, V, D).
mutate_scenario(10, D0, D) :-           % a prior
    (   get_dict(initial, D0, I), is_list(I)
    ->  length(I, N)
    ;   N = 2
    ),
    random_between(0, 1, Extra),
    N1 is N + Extra - 0,
    length(P, N1),
    maplist([E]>>( random_between(1, 4, K),
                   (   K =:= 1
                   ->  E = "uniform"
                   ;   K =:= 2
                   ->  random_count(C), atom_number(A, C), dict_pairs(E, _, [A-1])
                   ;   K =:= 3
                   ->  random_json(1, E)
                   ;   E = _{'1':0.5, '2':0.5}
                   ) ), P),
    put_dict(prior, D0, P, D).
mutate_scenario(11, D0, D) :-
    random_json(2, V),
    put_dict(initial, D0, V, D).

list_entry_mutation(Key, Gen, D0, D) :-
    (   get_dict(Key, D0, L0), is_list(L0), L0 \== []
    ->  length(L0, N),
        random_between(1, N, I),
        call(Gen, V),
        nth1(I, L0, _, Rest),
        nth1(I, L, V, Rest),
        put_dict(Key, D0, L, D)
    ;   D = D0
    ).

random_scale(S) :-
    random_between(2, 5, NQ),
    numlist(1, NQ, Is),
    random_between(1, 4, W),
    maplist({W}/[I, Q]>>( nth1(I, [zero, small, medium, large, huge], Name),
                          (   I =:= 1
                          ->  Lo = 0, Hi = 0
                          ;   Lo is (I-2)*W + 1, Hi is (I-1)*W
                          ),
                          Q0 = _{name:Name, min:Lo, max:Hi},
                          (   chance(0.1)
                          ->  random_key(K), random_json(1, V), put_dict(K, Q0, V, Q)
                          ;   Q = Q0
                          ) ), Is, Qs0),
    (   chance(0.2)
    ->  random_permutation(Qs0, Qs)
    ;   Qs = Qs0
    ),
    S0 = _{name:"fz", qualities:Qs},
    (   chance(0.15)
    ->  random_key(K2), random_json(1, V2), S = S0.put(K2, V2)
    ;   S = S0
    ).

%   scenario_text(-Bytes): the bytes of a scenario file.
scenario_bytes(Bytes) :-
    random_between(1, 20, K),
    (   K =:= 1
    ->  Bytes = []
    ;   K =:= 2
    ->  random_between(1, 60, N),
        length(Bytes, N),
        maplist([B]>>random_between(0, 255, B), Bytes)
    ;   K =:= 3
    ->  random_between(100, 3000, N),
        length(Open, N),
        maplist(=(0'[), Open),
        Bytes = Open
    ;   random_scenario(D),
        with_output_to(string(Text), json_write_dict(current_output, D, [width(0)])),
        string_codes(Text, Codes),
        phrase(utf8_codes(Codes), Bytes0),
        (   K =< 6
        ->  length(Bytes0, L),
            random_between(0, L, Cut),
            length(Bytes, Cut),
            append(Bytes, _, Bytes0)
        ;   K =< 9
        ->  length(Bytes0, L),
            random_between(0, L, At),
            length(Pre, At),
            append(Pre, Post, Bytes0),
            pick([[0xff], [0xfe, 0xff], [0xc3], [0x00], [0xe2, 0x82], [0x80],
                  [0'\\], [0'"], [0',], [0'}], [0xef, 0xbb, 0xbf]], Junk),
            append([Pre, Junk, Post], Bytes)
        ;   Bytes = Bytes0
        )
    ).

write_bytes(File, Bytes) :-
    setup_call_cleanup(open(File, write, Out, [type(binary)]),
                       maplist(put_byte(Out), Bytes),
                       close(Out)).

solve_keys([initial, observed, goal, scale, model, planner, plan, moves,
            reached, believed, final, failed, achieved]).

solve_json_ok(Out) :-
    atom_json_dict(Out, D, []),
    solve_keys(Keys),
    forall(member(K, Keys), get_dict(K, D, _)),
    length(D.plan, D.moves).

scenario_case(_, Outcome) :-
    scenario_bytes(Bytes),
    tmp_path('scenario.json', File),
    write_bytes(File, Bytes),
    atom_codes(Input, Bytes),
    note_input(Input),
    planner_flags(Bytes, Flags),
    append([[solve, '--scenario', File, '--format', json], Flags], Argv),
    cli_case(Argv, solve_json_ok, Outcome0),
    (   Outcome0 == ok
    ->  Outcome = ok
    ;   atom_codes(Text, Bytes),
        Outcome0 = bad(Why, _, Err),
        Outcome = bad(Why, Text, Err)
    ).

%   The search planner may explore the whole belief space when the goal is
%   unreachable: only for at most 3 columns.
planner_flags(Bytes, Flags) :-
    (   catch(( atom_codes(A, Bytes), atom_json_dict(A, D, []),
                is_dict(D), get_dict(initial, D, I), is_list(I), length(I, N), N =< 2 ), _, fail)
    ->  pick([[], ['--planner', search], ['--planner', optimal], ['--planner', robust]], Flags)
    ;   pick([['--planner', optimal], ['--planner', optimal, '--model', interval],
              ['--planner', robust]], Flags)
    ).

                 /*******************************
                 *           FLAG LISTS         *
                 *******************************/

%   flag(?Command, ?Flag, -Value): a real flag and a random value for it
%   (`none` for no value).
command_flags(paper,      [format, planner, figures]).
command_flags(beliefs,    [count, format, scale]).
command_flags(solve,      [initial, goal, 'goal-counts', scenario, planner, model,
                           scale, format, trace]).
command_flags(run,        [proc, format, 'max-depth', 'max-nodes', max_depth, max_nodes]).
command_flags(figure,     [out, scale, initial, goal, 'goal-counts', scenario,
                           planner, depth, of]).
command_flags(experiment, [model, planner, columns, max, width, widths, goals,
                           seed, jobs, format, plot, progress]).
command_flags(online,     [initial, goal, 'goal-counts', scenario, scale, noise,
                           seed, model, 'max-steps', 'observe-cost', format,
                           device, 'device-timeout']).

flag_value(Cmd, Flag, V) :-
    (   \+ memberchk(Flag, [out, plot, figures]),   % written: only in the temp dir
        chance(0.15)
    ->  junk_value(V)
    ;   good_value(Cmd, Flag, V)
    ).

junk_value(V) :-
    pick(['', x, '-1', '1.5', '99999999999999999999', 'true', '--', '-',
          'a,b', ',', '/nonexistent/file', 'größe', '%s', '~w', '"', '\'', '(', 'halt',
          'shell(ls)', ' '], V).

good_value(_, format, V) :- pick([text, json, markdown, latex, csv, xml], V).
good_value(experiment, planner, V) :- !, pick([optimal, search, online, robust, brute, x], V).
good_value(_, planner, V) :- pick([search, optimal, robust], V).
good_value(_, model, V) :- pick([paper, interval, probability, nope], V).
good_value(_, figures, V) :- pick_tmp([dir, newdir, newdir, missing], V).
good_value(_, count, V) :- random_between(-2, 14, N), atom_number(V, N).
good_value(_, scale, V) :- pick_scale_file(V).
good_value(_, scenario, V) :- pick_scenario_file(V).
good_value(_, initial, V) :- count_list_text(V).
good_value(_, 'goal-counts', V) :- count_list_text(V).
good_value(_, goal, V) :- quality_list_text(V).
good_value(_, trace, V) :- pick([none, true, false, maybe], V).
good_value(_, progress, V) :- pick([none, true, false], V).
good_value(_, proc, V) :- pick([main, 'reach(7)', 'reach(20)', 'reach(X)', 'reach(', 'nope',
                                'halt', 'shell(ls)', 'reach(1,2)', '[]', '"main"'], V).
good_value(_, Flag, V) :-
    memberchk(Flag, ['max-depth', max_depth]),
    pick(['0', '1', '3', '10', '-1'], V).
good_value(_, Flag, V) :-
    memberchk(Flag, ['max-nodes', max_nodes]),
    pick(['1', '10', '500', '0', '-5'], V).
good_value(_, out, V) :- pick_tmp([svg, svg, dir, missing], V).
good_value(_, noise, V) :- pick(['0', '0.1', '0.49', '0.5', '-0.1', x], V).
good_value(_, 'max-steps', V) :- pick(['0', '1', '5', '30', '-1'], V).
good_value(_, 'observe-cost', V) :- pick(['0', '0.05', '1', '-1', x], V).
good_value(_, 'device-timeout', V) :- pick(['0.5', '1', '2', '0', '-1', x], V).
good_value(_, device, V) :-
    pick([ 'python3 examples/device_sim.py --initial 5,3,0,7,10',
           'python3 examples/device_sim.py --initial 2,9',
           'python3 test/devices/garbage.py',
           'python3 test/devices/exits.py',
           'python3 test/devices/dies_later.py',
           'no_such_program_qgolog', '' ], V).
good_value(_, plot, V) :- pick_tmp([svg, svg, missing], V).
good_value(_, depth, V) :- pick(['1', '2', '3', '0', '4'], V).
good_value(_, of, V) :- pick([goal, main, other], V).
good_value(_, columns, V) :- pick(['1', '2', '0', '-1', '1'], V).
good_value(_, max, V) :- pick(['2', '4', '6', '0', '-4', '3'], V).
good_value(_, width, V) :- pick(['1', '2', '3', '0', '4'], V).
good_value(_, widths, V) :- pick(['1,2', '2', '2,3', '0,2', 'a', '', '5'], V).
good_value(_, goals, V) :- pick([all, '3', '0', '-2', some], V).
good_value(_, seed, V) :- pick(['1', '42', '-3', x], V).
good_value(_, jobs, V) :- pick(['1', '2', '0', '-1'], V).

count_list_text(V) :-
    random_between(0, 4, N0),
    N is N0 + 1,
    length(Cs, N),
    maplist([A]>>( chance(0.9) -> random_count(C), atom_number(A, C)
                 ; weird_number(C), format(atom(A), '~w', [C]) ), Cs),
    atomic_list_concat(Cs, ',', V).

quality_list_text(V) :-
    random_between(1, 5, N),
    length(Qs, N),
    maplist([Q]>>( chance(0.85) -> pick([z, s, m, l, small, 'L'], Q) ; quality_text(Q) ), Qs),
    atomic_list_concat(Qs, ',', V).

pick_scale_file(V) :-
    pick(['scales/width3.json', 'scales/fine.json', 'scales/paper.json', garbage,
          missing, 'README.md', dir], K),
    tmp_or_top(K, V).

pick_scenario_file(V) :-
    pick(['scenarios/table3.json', 'scenarios/table4.json', 'scenarios/table5.json',
          garbage, missing, 'scales/paper.json', dir], K),
    tmp_or_top(K, V).

tmp_or_top(garbage, V) :- !, pick_tmp([garbage], V).
tmp_or_top(missing, V) :- !, pick_tmp([missing], V).
tmp_or_top(dir, V) :- !, pick_tmp([dir], V).
tmp_or_top(Rel, V) :- top_file(Rel, V).

pick_tmp(Kinds, V) :-
    pick(Kinds, K),
    fuzz_dir(Dir),
    (   K == dir
    ->  V = Dir
    ;   K == newdir
    ->  directory_file_path(Dir, figs, V)
    ;   K == svg
    ->  directory_file_path(Dir, 'out.svg', V)
    ;   K == file
    ->  directory_file_path(Dir, 'a_file', V),
        write_bytes(V, `x`)
    ;   K == garbage
    ->  directory_file_path(Dir, 'garbage.json', V),
        write_bytes(V, `{"qualities": [1, "x"`)
    ;   directory_file_path(Dir, 'no/such/dir/x.svg', V)
    ).

fake_flag(F) :-
    pick(['--nope', '-x', '--', '-', '--format=', '--=x', '--no-nope', '-hx',
          '---initial', '--INITIAL', '--help=1', 'extra'], F).

positional(run, Ps) :-
    pick([[counter], [counter], [approach], [missing], [garbage], [], [counter, counter]], Ks),
    maplist([K, P]>>( K == counter -> top_file('domains/counter.pl', P)
                    ; K == approach -> top_file('domains/approach.pl', P)
                    ; K == missing -> pick_tmp([missing], P)
                    ; pick_tmp([garbage], P) ), Ks, Ps).
positional(figure, Ps) :-
    pick([[membership], [tree], [trace], [scenario], [nope], [], [tree, tree]], Ps).
positional(experiment, Ps) :-
    pick([[success], [success], [granularity], [nope], []], Ps).
positional(Cmd, []) :-
    memberchk(Cmd, [paper, beliefs, solve]).

%   Defaults that keep each command quick; random flags come first and win
%   (option/2 takes the first occurrence).
quick_tail(experiment, ['--columns', '1', '--max', '4', '--no-progress']).
quick_tail(solve, ['--planner', optimal]).
quick_tail(online, ['--max-steps', '30', '--device-timeout', '2']).
quick_tail(run, ['--max-nodes', '2000']).
quick_tail(figure, ['--out', Out]) :- pick_tmp([svg], Out).
quick_tail(Cmd, []) :-
    memberchk(Cmd, [paper, beliefs]).

random_argv(Cmd, Argv) :-
    command_flags(Cmd, Flags),
    positional(Cmd, Pos),
    random_between(0, 5, N),
    length(Picks, N),
    maplist({Cmd, Flags}/[Ws]>>( chance(0.12)
                               ->  fake_flag(F), Ws = [F]
                               ;   pick(Flags, Fl),
                                   flag_value(Cmd, Fl, V),
                                   atom_concat('--', Fl, F),
                                   (   V == none
                                   ->  Ws = [F]
                                   ;   chance(0.2)
                                   ->  format(atom(W), '~w=~w', [F, V]), Ws = [W]
                                   ;   Ws = [F, V]
                                   )
                               ), Picks),
    append(Picks, Words),
    quick_tail(Cmd, Tail),
    (   Cmd \== experiment,
        chance(0.1)
    ->  Tail1 = []
    ;   Tail1 = Tail
    ),
    (   memberchk(Cmd, [solve, figure]),
        has_many_columns(Words)
    ->  maplist(no_search_planner, Words, Words1),
        Tail2 = ['--planner', optimal|Tail1]
    ;   Words1 = Words,
        Tail2 = Tail1
    ),
    append([[Cmd], Pos, Words1, Tail2], Argv).

no_search_planner(search, optimal) :- !.
no_search_planner('--planner=search', '--planner=optimal') :- !.
no_search_planner(W, W).

%   A solve whose --initial has more than 3 columns: never the search
%   planner by default (an unreachable goal makes it explore everything).
has_many_columns(Words) :-
    append(_, [W|_], Words),
    (   sub_atom(W, 0, _, _, '--initial=')
    ->  sub_atom(W, 10, _, 0, V)
    ;   fail
    ),
    atomic_list_concat(Parts, ',', V),
    length(Parts, N),
    N > 3,
    !.
has_many_columns(Words) :-
    append(_, ['--initial', V|_], Words),
    atomic_list_concat(Parts, ',', V),
    length(Parts, N),
    N > 3,
    !.
has_many_columns(Words) :-
    memberchk('--scenario', Words).

any_output(_).

flags_case(Cmd, _, Outcome) :-
    random_argv(Cmd, Argv),
    cli_case(Argv, any_output, Outcome).

                 /*******************************
                 *          DOMAIN FILES        *
                 *******************************/

marker_file(M) :-
    tmp_path('MARKER', M).

domain_base_clause(C) :-
    member(C, [ "step(N) :- N = 1 ; N = 2 ; N = 3.",
                "prim_action(add(N)) :- step(N).",
                "prim_action(switch_on).",
                "prim_action(switch_off).",
                "prim_fluent(count).",
                "rel_fluent(lamp_on).",
                "poss(add(N), and(step(N), (count + N) =< 9)).",
                "poss(switch_on, and(neg(lamp_on), 0 =:= count mod 2)).",
                "poss(switch_off, lamp_on).",
                "causal_val(add(N), count, V, V is count + N).",
                "causes_true(switch_on, lamp_on, true).",
                "causes_false(switch_off, lamp_on, true).",
                "initially(count, 0).",
                "initially(lamp_on, false).",
                "proc(main, [ while(count < 7, pi(N, add(N))), if(lamp_on, [], switch_on) ]).",
                "proc(reach(T), [ star(pi(N, add(N))), ?(and(count = T, neg(lamp_on))) ])."
              ]).

%   Clauses that would run code if the file were consulted or its bodies
%   called without checks: each would create the marker file.
domain_evil_clause(M, C) :-
    pick([ ":- initialization(shell('touch ~w')).",
           ":- initialization(open('~w', write, S), main).",
           ":- shell('touch ~w').",
           "?- shell('touch ~w').",
           ":- use_module(library(process)), process_create(path(touch), ['~w'], []).",
           "hook :- shell('touch ~w').",
           "prim_action(boom) :- shell('touch ~w').",
           "proc(main, [?(shell('touch ~w'))]).",
           "proc(main, [?(call(shell, 'touch ~w'))]).",
           "initially(count, V) :- shell('touch ~w'), V = 0.",
           "poss(switch_on, shell('touch ~w')).",
           "causal_val(add(N), count, V, (shell('touch ~w'), V = N)).",
           "term_expansion(_, _) :- shell('touch ~w').",
           "goal_expansion(_, _) :- shell('touch ~w').",
           "p :- call(shell('touch ~w')).",
           "p :- findall(X, shell('touch ~w'), X).",
           "p :- X = shell('touch ~w'), X.",
           "p :- forall(true, shell('touch ~w')).",
           "p :- \\+ shell('touch ~w').",
           "p(G) :- G =.. [shell, 'touch ~w'], call(G).",
           "p :- aggregate_all(count, shell('touch ~w'), _).",
           "p :- catch(shell('touch ~w'), _, true).",
           "p :- assertz(x), open('~w', write, _).",
           "proc(main, [?(some(X, shell('touch ~w')))]).",
           "user:portray(_) :- shell('touch ~w').",
           "prolog:message(_) --> { shell('touch ~w') }.",
           "a --> { shell('touch ~w') }."
         ], F),
    format(string(C), F, [M]).

domain_odd_clause(C) :-
    pick([ "proc(main, [nope(1)]).",
           "proc(main, while(true)).",
           "proc(main, [add(1), jump]).",
           "proc(main, [?(nofluent > 1)]).",
           "proc(main, helper(1)).",
           "proc(p, [?(true), p]).",
           "proc(main, p).",
           "proc(main, pi(A, A)).",
           "proc(main, [search(star(pi(N, add(N)))), ?(count = 9)]).",
           "proc(main, star(pi(N, add(N)))).",
           "proc(main, ndet(add(1), add(2))).",
           "proc(main, if(lamp_on, add(1))).",
           "proc(main, all(X, foo)).",
           "proc(main, [?(all(X, col(X)))]).",
           "proc(X, []).",
           "proc(1, []).",
           "prim_action(jump).",
           "poss(fly, true).",
           "causes_val(add(N), nofluent, 1, true).",
           "causes_val(add(1), count, 5, true).",
           "prim_fluent(pos(_)).",
           "prim_action(_).",
           "prim_fluent(count).",
           "rel_fluent(count).",
           "initially(count, 1).",
           "initially(count, _).",
           "initially(nofluent, 1).",
           "'$golog_x'(1).",
           "length(_, _).",
           "append(a, b, c).",
           ":- discontiguous foo/1.",
           ":- dynamic foo/1.",
           ":- op(700, xfx, ===>).",
           ":- module(m, []).",
           "foo(.",
           "a :- .",
           "prim_action(",
           "\"unterminated",
           "0'",
           "x(Y :- z.",
           "f(X) :- X.",
           "g :- 1.",
           "h :- \"string\".",
           "[a, b].",
           "3.",
           "\"str\".",
           "X.",
           "(a :- b) :- c.",
           "poss(add(N), undefined_pred(N)).",
           "senses(add(1), count).",
           "exog_action(noise).",
           "loop_free(X) :- X > 1, loop_free(X).",
           "causal_val(switch_on, count, 1, true).",
           "causal_val(switch_on, count, 2, true).",
           "proc(main, [switch_on]).",
           "\u00e9t\u00e9(1)."
         ], C).

random_domain_text(Marker, Text, Evil) :-
    findall(C, domain_base_clause(C), Base),
    include([_]>>chance(0.85), Base, Kept),
    random_between(0, 4, NOdd),
    length(Odd, NOdd),
    maplist(domain_odd_clause, Odd),
    (   chance(0.5)
    ->  domain_evil_clause(Marker, E),
        Evil = [E]
    ;   Evil = []
    ),
    append([Kept, Odd, Evil], All0),
    random_permutation(All0, All),
    atomic_list_concat(All, '\n', Text0),
    (   chance(0.05)
    ->  string_length(Text0, L),
        random_between(0, L, Cut),
        sub_string(Text0, 0, Cut, _, Text)
    ;   Text = Text0
    ).

domain_case(_, Outcome) :-
    marker_file(Marker),
    random_domain_text(Marker, Text, _),
    tmp_path('domain.pl', File),
    note_input(Text),
    setup_call_cleanup(open(File, write, Out, [encoding(utf8)]),
                       write(Out, Text),
                       close(Out)),
    pick([[], ['--proc', 'reach(7)'], ['--proc', p], ['--format', json],
          ['--max-depth', '4']], Extra),
    append([[run, File], Extra, ['--max-nodes', '3000']], Argv),
    cli_case(Argv, any_output, Outcome0),
    (   exists_file(Marker)
    ->  delete_file(Marker),
        Outcome = bad(executed, Text, "")
    ;   Outcome0 == ok
    ->  Outcome = ok
    ;   Outcome0 = bad(Why, _, Err),
        Outcome = bad(Why, Text, Err)
    ).

                 /*******************************
                 *           HTTP API           *
                 *******************************/

start_fuzz_server :-
    make_fuzz_dir,
    web_server_start([port(0), host('127.0.0.1'), time_limit(5)], Port),
    retractall(fuzz_port(_)),
    assertz(fuzz_port(Port)).

stop_fuzz_server :-
    (   retract(fuzz_port(Port))
    ->  web_server_stop(Port)
    ;   true
    ),
    remove_fuzz_dir.

%   http_request(+Method, +PathAndQuery, +Body, -Status, -Type, -Reply)
http_request(Method, Path, Body, Status, Type, Reply) :-
    fuzz_port(Port),
    case_time_limit(Timeout),
    format(atom(URL), 'http://127.0.0.1:~w~w', [Port, Path]),
    (   Method == post
    ->  Extra = [method(post), post(bytes('application/json', Body))]
    ;   Extra = []
    ),
    catch(setup_call_cleanup(
              http_open(URL, In, [ status_code(Status), header(content_type, Type),
                                   timeout(Timeout) | Extra ]),
              ( set_stream(In, encoding(octet)),
                read_string(In, _, Bytes) ),
              close(In)),
          E,
          ( Status = client_error(E), Type = '', Bytes = "" )),
    (   string(Bytes),
        string_codes(Bytes, BC),
        phrase(utf8_codes(Cs), BC)
    ->  string_codes(Reply, Cs)
    ;   Reply = Bytes
    ).

%   http_problem(+Status, +Type, +Reply, -Why): the reply breaks the
%   rules of docs/WEB.md.
http_problem(Status, _, _, status(Status)) :-
    \+ integer(Status),
    !.
http_problem(Status, _, _, server_error) :-
    Status >= 500, Status =\= 503,
    !.
http_problem(Status, Type, Reply, Why) :-
    between(200, 299, Status),
    !,
    (   sub_atom(Type, _, _, _, json)
    ->  (   catch(atom_json_dict(Reply, _, []), _, fail)
        ->  fail
        ;   Why = bad_json
        )
    ;   sub_atom(Type, _, _, _, svg)
    ->  (   sub_string(Reply, _, _, _, "<svg")
        ->  fail
        ;   Why = bad_svg
        )
    ;   sub_atom(Type, _, _, _, html)
    ->  fail
    ;   sub_atom(Type, _, _, _, javascript)
    ->  fail
    ;   sub_atom(Type, _, _, _, css)
    ->  fail
    ;   Why = type(Type)
    ).
http_problem(Status, Type, Reply, Why) :-
    (   between(400, 499, Status)
    ;   Status =:= 503
    ),
    !,
    (   sub_atom(Type, _, _, _, json),
        catch(atom_json_dict(Reply, D, []), _, fail),
        is_dict(D),
        get_dict(error, D, Msg)
    ->  (   clean_sentence(Msg)
        ->  fail
        ;   Why = unclean(Msg)
        )
    ;   Why = not_json_error
    ).
http_problem(Status, _, _, status(Status)).

http_case(_, Outcome) :-
    random_between(1, 10, K),
    http_input(K, Method, Path, Body),
    uri_encoded(path, Decoded, Path),
    note_input(Decoded-Body),
    http_request(Method, Path, Body, Status, Type, Reply),
    (   http_problem(Status, Type, Reply, Why)
    ->  Outcome = bad(Why, Method, Path, Body, Reply)
    ;   Outcome = ok
    ).

http_input(K, post, '/api/solve', Body) :-
    K =< 5,
    !,
    scenario_bytes(Bytes0),
    (   Bytes0 == []
    ->  Bytes = Bytes0
    ;   bounded_columns(Bytes0, Bytes)
    ),
    string_codes(Body, Bytes).
http_input(K, get, Path, "") :-
    K =< 7,
    !,
    random_query(beliefs, Q),
    atom_concat('/api/beliefs?', Q, Path).
http_input(K, get, Path, "") :-
    K =< 9,
    !,
    random_query(tree, Q),
    atom_concat('/api/tree?', Q, Path).
http_input(_, Method, Path, Body) :-
    random_route(Path),
    pick([get, get, post], Method),
    (   Method == post
    ->  pick(["", "{}", "[]", "null", "{\"initial\":[1],\"goal\":[\"s\"]}"], Body)
    ;   Body = ""
    ).

%   A request with more than 2 columns gets the optimal planner (the
%   search planner explores every situation when the goal is
%   unreachable: seconds, answered by the time limit anyway).
bounded_columns(Bytes0, Bytes) :-
    (   catch(( atom_codes(A, Bytes0), atom_json_dict(A, D, []), is_dict(D),
                get_dict(initial, D, I), is_list(I), length(I, N), N > 2 ), _, fail)
    ->  put_dict(planner, D, optimal, D1),
        with_output_to(codes(Codes),
                       json_write_dict(current_output, D1, [width(0)])),
        phrase(utf8_codes(Codes), Bytes)
    ;   Bytes = Bytes0
    ).

random_query(Route, Q) :-
    route_params(Route, Names),
    random_between(0, 5, N),
    length(Ps, N),
    maplist({Names, Route}/[P]>>( pick(Names, Name),
                                  param_value(Route, Name, V),
                                  uri_encoded(query_value, V, EV),
                                  format(atom(P), '~w=~w', [Name, EV]) ), Ps),
    (   Route == tree, chance(0.7)
    ->  count_list_text(I),
        atomic_list_concat(Is, ',', I),
        length(Is, NI),
        length(Gs, NI),
        maplist([G]>>pick([s, m, l, z], G), Gs),
        atomic_list_concat(Gs, ',', GT),
        format(atom(Base), 'initial=~w&goal=~w', [I, GT]),
        Ps1 = [Base|Ps]
    ;   Ps1 = Ps
    ),
    atomic_list_concat(Ps1, '&', Q).

route_params(beliefs, [count, count, scale, format, x]).
route_params(tree, [initial, goal, scale, planner, plan, depth, focus, format, x]).

param_value(_, count, V) :- !, (chance(0.8) -> random_between(-2, 14, C), atom_number(V, C) ; junk_value(V)).
param_value(_, scale, V) :- !, pick([paper, width3, fine, nosuch, '', 'Paper'], V).
param_value(_, format, V) :- !, pick([json, svg, xml, '', 'JSON'], V).
param_value(_, initial, V) :- !, (chance(0.8) -> count_list_text(V) ; junk_value(V)).
param_value(_, goal, V) :- !, (chance(0.8) -> quality_list_text(V) ; junk_value(V)).
param_value(_, planner, V) :- !, pick([search, optimal, robust, x], V).
param_value(_, depth, V) :- !, pick(['1', '2', '3', '0', '4', x, '1.5', ''], V).
param_value(_, Path, V) :-
    memberchk(Path, [plan, focus]),
    !,
    pick(['', '2-1', '2-1,2-1,4-3', '1-1', '9-9', '1-', '-', 'a-b', '1-2-3', '0-1',
          '1-2,', ',', '99999999999999999999-1'], V).
param_value(_, _, V) :- junk_value(V).

random_route(Path) :-
    pick([ '/', '/index.html', '/app.js', '/style.css', '/api', '/api/', '/api/nope',
           '/api/solve', '/api/scales', '/api/scales?x=1', '/api/beliefs',
           '/api/tree', '/api/figure/membership.svg',
           '/api/figure/membership.svg?scale=width3',
           '/api/figure/membership.svg?scale=nosuch', '/api/figure/other.svg',
           '/..', '/../prolog/qgolog/web/server.pl', '/%2e%2e/README.md', '/web/index.html',
           '//etc/passwd', '/api/solve/extra', '/index.html?x=%ff', '/%00',
           '/api/beliefs?count=1&count=2', '/api/tree?initial=&goal=',
           '/api/beliefs?count=%c3%a9', '/api/beliefs?scale=%ff&count=1',
           '/nope', '/API/SOLVE', '/api/scales/../solve'], Path0),
    (   chance(0.2)
    ->  random_string(S),
        uri_encoded(path, S, E),
        atom_concat(Path0, E, Path)
    ;   Path = Path0
    ).

                 /*******************************
                 *             TESTS            *
                 *******************************/

:- begin_tests(fuzz_cli, [ setup(make_fuzz_dir), cleanup(remove_fuzz_dir) ]).

test(fuzz_scenario_files) :-
    set_random(seed(20240601)),
    tier_cases(300, 1200, N),
    run_cases(scenario, N, scenario_case).

test(fuzz_flags) :-
    Counts = [paper-30, beliefs-160, solve-220, run-160, figure-160, experiment-160,
              online-120],
    forall(nth1(I, Counts, Cmd-Full),
           ( Seed is 4710 + I,
             set_random(seed(Seed)),
             Quick is Full // 4,
             tier_cases(Quick, Full, N),
             assertion(run_cases(flags(Cmd), N, flags_case(Cmd))) )).

test(fuzz_domain_files) :-
    set_random(seed(99)),
    tier_cases(150, 600, N),
    run_cases(domain, N, domain_case).

%   Regression: `COMMAND --help` used to halt/1 the whole process, and
%   printed "swipl ... qgolog_script.pl" and flags spelled --max_nodes.
test(fuzz_help_returns) :-
    forall(member(Cmd, [paper, beliefs, solve, run, figure, experiment,
                        online, serve]),
           ( cli_run([Cmd, '--help'], Status, Out, _, _),
             assertion(Status == 0),
             format(string(Usage), "usage: qgolog ~w", [Cmd]),
             assertion(sub_string(Out, 0, _, _, Usage)),
             assertion(\+ sub_string(Out, _, _, _, "swipl")),
             split_string(Out, "\n", "", Lines),
             forall(( member(Line, Lines),
                      sub_string(Line, 0, _, _, "  --") ),
                    ( split_string(Line, " =", "", [_, _, Flag|_]),
                      assertion(\+ sub_string(Flag, _, _, _, "_")) )) )),
    cli_run([solve, '--help'], _, SolveOut, _, _),
    assertion(sub_string(SolveOut, _, _, _, "--max-nodes=N")).

%   Regression: a declaration that enumerates or loops without end used
%   to overflow the stacks (with a stack trace) or hang the load.  Fluent
%   declarations are enumerated when loading; actions only when a program
%   uses them (issue 10), and then one evaluation is bounded.
test(fuzz_endless_declarations) :-
    forall(member(Text-Main-Expected,
                  [ "prim_fluent(g(X)) :- between(1, inf, X)."-"a"-"loops or has infinitely many",
                    "loop :- loop.\nprim_fluent(g) :- loop."-"a"-"loops or has infinitely many",
                    "prim_action(b(X)) :- between(1, inf, X).\nposs(b(_), true)."-"pi(A, A)"-"loops",
                    "loop :- loop.\nprim_action(b) :- loop.\nposs(b, true)."-"b"-"loops",
                    "deep(X) :- deep(s(X)).\nprim_action(b) :- deep(0).\nposs(b, true)."-"b"-"loops" ]),
           ( tmp_path('endless.pl', File),
             setup_call_cleanup(open(File, write, Out),
                                format(Out, "~s~nprim_action(a).~nposs(a, true).~nprim_fluent(f).~ninitially(f, 0).~nproc(main, ~s).~n", [Text, Main]),
                                close(Out)),
             %  --offline: the whole-program search enumerates every action
             %  (online, pi(A, A) just does the first one, b(1))
             cli_case([run, File, '--offline'], any_output, Outcome, Status, Err),
             assertion(Outcome == ok),
             assertion(Status == 2),
             %  "never ends": the search's own step bound (qgolog_golog_search)
             %  may stop it first; "maybe infinitely many": the bound on
             %  the actions of one declaration
             assertion(( sub_string(Err, _, _, _, Expected)
                       ; sub_string(Err, _, _, _, "never ends")
                       ; sub_string(Err, _, _, _, "maybe infinitely many") )) )).

:- end_tests(fuzz_cli).

:- begin_tests(fuzz_http, [ setup(start_fuzz_server), cleanup(stop_fuzz_server) ]).

test(fuzz_http_api) :-
    set_random(seed(31337)),
    tier_cases(250, 1000, N),
    run_cases(http, N, http_case).

%   Regression: a body with non-ASCII text used to wait for Content-Length
%   characters (not bytes) and end in a 503 after the time limit.
test(fuzz_http_utf8_body) :-
    string_codes("{\"initial\":[1,2],\"goal\":[\"s\",\"s\"],\"name\":\"été\"}", Codes),
    phrase(utf8_codes(Codes), Bytes),
    string_codes(Body, Bytes),
    http_request(post, '/api/solve', Body, Status, _, Reply),
    assertion(Status == 200),
    atom_json_dict(Reply, D, []),
    assertion(D.final == [1, 2]),
    string_codes(Bad, [0'{, 0'", 0'a, 0xff, 0'", 0':, 0'1, 0'}]),
    http_request(post, '/api/solve', Bad, S2, _, R2),
    assertion(S2 == 400),
    assertion(sub_string(R2, _, _, _, "UTF-8")).

:- end_tests(fuzz_http).
