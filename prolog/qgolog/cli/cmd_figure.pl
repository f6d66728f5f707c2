:- module(qgolog_cli_figure,
          [ cmd_figure/1                % +Argv
          ]).

/** <module> qgolog figure: the paper's figures and belief traces as SVG

    qgolog figure membership --out membership.svg [--scale FILE]
    qgolog figure tree --initial 5,3,0,7,10 --goal L,Z,S,S,L --depth 2 --out tree.svg
    qgolog figure trace --scenario scenarios/table5.json --out trace.svg [--of main]
    qgolog figure scenario --initial 7,2,0,11,6 --out scenario.svg
    qgolog figure tree --scenario scenarios/table5.json --out tree.pdf

The format follows the extension of --out: SVG is written directly, PNG
and PDF are converted from it by rsvg-convert or inkscape
(library(qgolog/figures/convert)).
*/

:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(qgolog/blocks/scenario)).
:- use_module(library(qgolog/figures/figures)).
:- use_module(library(qgolog/figures/convert)).
:- use_module(library(qgolog/cli/qgolog)).
:- use_module(library(qgolog/cli/cmd_solve)).
:- use_module(library(qgolog/cli/scenario_flags)).

opt_type(out,         out,         file(write)).
opt_type(scale,       scale,       file(read)).
opt_type(initial,     initial,     atom).
opt_type(goal,        goal,        atom).
opt_type(goal_counts, goal_counts, atom).
opt_type(scenario,    scenario,    file(read)).
opt_type(planner,     planner,     oneof([search, engine, optimal, robust])).
opt_type(depth,       depth,       between(1, 3)).
opt_type(of,          of,          oneof([goal, main])).

opt_help(help(usage), " figure membership|tree|trace|scenario --out FILE [options]").
opt_help(out,         "The file to write (required): .svg, or .png/.pdf with rsvg-convert or inkscape installed").
opt_help(scale,       "A scale JSON file (default: the paper's)").
opt_help(initial,     "True initial counts, e.g. 5,3,0,7,10").
opt_help(goal,        "Goal qualities, e.g. L,Z,S,S,L (tree, trace; optional for scenario)").
opt_help(goal_counts, "A goal configuration of counts instead of --goal").
opt_help(scenario,    "A scenario JSON file instead of --initial/--goal").
opt_help(planner,     "The planner whose plan is marked or traced (default search)").
opt_help(depth,       "Depth of the situation tree, 1-3 (default 2)").
opt_help(of,          "trace: plot the degree of each goal quality (goal, default) or the main belief (main)").

%!  cmd_figure(+Argv:list(atom)) is det.
%
%   Write one figure.

cmd_figure(Argv) :-
    argv_options(Argv, Positional, Options, []),
    (   Positional = [Kind]
    ->  true
    ;   cli_fail("Say which figure: qgolog figure membership|tree|trace|scenario --out FILE.")
    ),
    (   option(out(File), Options)
    ->  cli_output_file(File)
    ;   cli_fail("Give the output file with --out FILE.svg (or .png, .pdf).")
    ),
    figure_file_format(File, Format),
    (   Format == svg
    ->  figure(Kind, Options, File)
    ;   svg_converter(_)
    ->  setup_call_cleanup(
            tmp_file_stream(utf8, Tmp0, S0),
            ( close(S0),
              file_name_extension(Tmp0, svg, Tmp),
              call_cleanup(( figure(Kind, Options, Tmp),
                             svg_convert(Tmp, Format, File) ),
                           catch(delete_file(Tmp), _, true)) ),
            delete_file(Tmp0))
    ;   throw(error(qgolog(no_svg_converter(Format)), _))
    ),
    format(user_error, "Wrote ~w~n", [File]).

figure(membership, Options, File) :-
    !,
    scale_option(Options, Scale),
    membership_figure(Scale, File).
figure(scenario, Options, File) :-
    !,
    request_from_options(Options, false, Request),
    scenario_figure(Request, [], File).
figure(tree, Options, File) :-
    !,
    request_from_options(Options, true, Request),
    option(depth(D), Options, 2),
    tree_figure(Request, [depth(D)], File).
figure(trace, Options, File) :-
    !,
    request_from_options(Options, true, Request),
    option(of(Of), Options, goal),
    trace_figure(Request, [of(Of)], File).
figure(Kind, _, _) :-
    fail_with("Unknown figure \"~w\" (one of: membership, tree, trace, scenario).", [Kind]).

%   A request dict from --scenario and the flags (flags win).
request_from_options(Options, NeedGoal, Request) :-
    one_goal_flag(Options),
    (   option(scenario(SFile), Options)
    ->  scenario_from_file(SFile, R0)
    ;   R0 = _{}
    ),
    (   option(scale(_), Options)
    ->  scale_option(Options, Scale),
        R1 = R0.put(scale, Scale)
    ;   R1 = R0
    ),
    (   option(initial(IT), Options)
    ->  parse_count_list(initial, IT, Initial),
        R2 = R1.put(initial, Initial)
    ;   R2 = R1
    ),
    (   option(goal(GT), Options)
    ->  split_string(GT, ",", " ", Parts),
        maplist([S, A]>>atom_string(A, S), Parts, Goal),
        del_dict_key(goal_counts, R2, R2a),
        R3 = R2a.put(goal, Goal)
    ;   option(goal_counts(CT), Options)
    ->  parse_count_list(goal_counts, CT, GC),
        del_dict_key(goal, R2, R2a),
        R3 = R2a.put(goal_counts, GC)
    ;   R3 = R2
    ),
    (   option(planner(P), Options)
    ->  R = R3.put(planner, P)
    ;   R = R3
    ),
    (   get_dict(initial, R, _)
    ->  true
    ;   cli_fail("Give the initial counts with --initial C1,C2,... or a --scenario file.")
    ),
    (   NeedGoal == true,
        \+ get_dict(goal, R, _),
        \+ get_dict(goal_counts, R, _)
    ->  cli_fail("Give the goal with --goal Q1,Q2,... (or --goal-counts, or a --scenario file).")
    ;   true
    ),
    Request = R.

del_dict_key(Key, D0, D) :-
    (   del_dict(Key, D0, _, D1)
    ->  D = D1
    ;   D = D0
    ).

fail_with(Format, Args) :-
    format(string(Message), Format, Args),
    cli_fail(Message).
