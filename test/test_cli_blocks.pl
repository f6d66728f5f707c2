:- module(test_cli_blocks, []).

/*  The moving-blocks commands of the CLI, run in-process: paper, beliefs,
    solve; their outputs and their errors (exit status 2, one sentence).  */

:- use_module(library(plunit)).
:- use_module(cli_capture).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/cli/qgolog)).

run_cli(Argv, Status, Out, Err) :-
    cli_run(Argv, Status, Out, Err).

json_out(Argv, Dict) :-
    run_cli(Argv, 0, Out, _),
    atom_json_dict(Out, Dict, [value_string_as(atom)]).

one_error_line(Err) :-
    split_string(Err, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    Lines = [Line],
    sub_string(Line, 0, _, _, "ERROR: "),
    \+ sub_string(Line, _, _, _, "Unknown procedure").

:- begin_tests(cli_blocks).

test(paper_text) :-
    run_cli([paper], 0, Out, _),
    assertion(sub_string(Out, _, _, _, "Table 1. Belief fluents table for 11 blocks")),
    assertion(sub_string(Out, _, _, _, "Plan (9 moves): move(1,2) move(1,3) move(1,3) move(4,3) move(4,3) move(4,3) move(5,3) move(5,3) move(5,3)")),
    assertion(sub_string(Out, _, _, _, "Goal achievement                          no    yes    yes     yes    yes")).

test(paper_json) :-
    json_out([paper, '--format', json], D),
    T5 = D.table5,
    assertion(T5.result.final == [8, 0, 3, 4, 10]),
    assertion(T5.result.achieved == [false, true, true, true, true]),
    assertion(length(D.table2, 4)).

test(paper_markdown_latex) :-
    run_cli([paper, '--format', markdown], 0, Md, _),
    assertion(sub_string(Md, _, _, _, "| Finally blocks in col. | 7 | 7 | 11 | 5 | 3 |")),
    run_cli([paper, '--format', latex], 0, Tex, _),
    assertion(sub_string(Tex, _, _, _, "\\begin{tabular}")).

test(paper_optimal_same_achievement) :-
    json_out([paper, '--format', json, '--planner', optimal], D),
    assertion(D.table3.result.moves == 9),
    assertion(D.table5.result.achieved == [false, true, true, true, true]).

test(paper_figures) :-
    tmp_file(figs, Dir),
    run_cli([paper, '--figures', Dir], 0, _, _),
    directory_files(Dir, Files),
    include([F]>>file_name_extension(_, svg, F), Files, Svgs),
    assertion(length(Svgs, 6)),
    delete_directory_and_contents(Dir).

test(beliefs_json) :-
    json_out([beliefs, '--count', '9', '--format', json], D),
    member(Row, D.rows),
    Row.label == 'large(n,s)',
    !,
    assertion(Row.cells == [null, null, null, 1, 0.75, 0.5, 0.25, null, null, null, null, null, null]).

test(solve_json_keys) :-
    json_out([solve, '--initial', '7,2,0,11,6', '--goal', 'S,S,M,M,S', '--format', json, '--trace'], D),
    forall(member(K, [initial, observed, goal, planner, plan, moves, reached,
                      believed, final, failed, achieved, trace]),
           assertion(get_dict(K, D, _))),
    assertion(D.plan == [[1,2],[1,3],[1,3],[4,3],[4,3],[4,3],[5,3],[5,3],[5,3]]),
    assertion(D.final == [4, 3, 8, 8, 3]),
    assertion(length(D.trace, 10)).

test(solve_goal_counts_scenario) :-
    json_out([solve, '--scenario', 'scenarios/table4.json', '--goal-counts', '7,7,11,5,3',
              '--format', json], D),
    assertion(D.goal == [medium, medium, large, medium, small]),
    assertion(D.final == [7, 7, 11, 5, 3]).

test(solve_other_scale) :-
    json_out([solve, '--initial', '3,9,0,6', '--goal', 'M,S,S,M', '--scale', 'scales/width3.json',
              '--format', json], D),
    assertion(D.scale == width3),
    assertion(D.reached == true).

test(solve_robust) :-
    json_out([solve, '--scenario', 'scenarios/table5.json', '--planner', robust, '--format', json], D),
    assertion(D.p_success =:= 0.25),
    assertion(D.changes == [4, -1, 1, -4, 0]).

test(solve_unreachable_closest) :-
    json_out([solve, '--initial', '0,0,0', '--goal', 'L,L,L', '--format', json], D),
    assertion(D.reached == false),
    assertion(D.plan == []).

test(errors, forall(member(Argv-Text,
        [ [solve, '--initial', '7,2,-1', '--goal', 'S,S,S']-"\"-1\" is not a count",
          [solve, '--initial', '7,2,1.5', '--goal', 'S,S,S']-"\"1.5\" is not a count",
          [solve, '--initial', '7,2,13', '--goal', 'S,S,S']-"above the top",
          [solve, '--initial', '7,2', '--goal', 'S,S,S']-"the goal has 3 columns",
          [solve, '--initial', '7,2', '--goal', 'S,Q']-"Unknown quality \"Q\"",
          [solve, '--initial', '7,2', '--goal', 'S,S', '--planner', fast]-"--planner",
          [solve, '--initial', '7,2', '--goal', 'S,S', '--colour', red]-"Unknown option",
          [solve, '--scenario', 'no/such/file.json']-"",
          [solve]-"Give the initial counts",
          [beliefs, '--count', '13']-"above the top",
          [beliefs]-"Give the count",
          [nosuch]-"Unknown command"
        ]))) :-
    run_cli(Argv, Status, _, Err),
    assertion(Status == 2),
    assertion(one_error_line(Err)),
    assertion(sub_string(Err, _, _, _, Text)).

test(malformed_scenario) :-
    tmp_file_stream(text, F, S),
    format(S, "{\"initial\": [1, 2], \"goal\": ", []),
    close(S),
    run_cli([solve, '--scenario', F], Status, _, Err),
    delete_file(F),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "malformed JSON")).

:- end_tests(cli_blocks).
