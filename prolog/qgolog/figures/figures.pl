:- module(qgolog_figures,
          [ write_paper_figures/1,      % +Dir
            membership_figure/2,        % +Scale, +File
            scenario_figure/3,          % +Request, +Options, +File
            tree_figure/3,              % +Request, +Options, +File
            trace_figure/3,             % +Request, +Options, +File
            figure_svg/3                % +Kind, +Spec, -SVG
          ]).

/** <module> The paper's figures and the belief trace, as standalone SVG

One predicate per figure writes it to a file; figure_svg/3 gives the same
SVG text for the web explorer.  The figures:

  - `scenario`: the basic scenario setup (the paper's Fig. 1);
  - `tree`: the tree of situations near the root (Fig. 2), plan marked;
  - `membership`: the triangular membership functions (Fig. 3);
  - `trace`: the degrees of each column's goal quality (or the main
    beliefs) over the steps of a plan.

Requests are the dicts of qgolog_blocks_solve:solve/2 (checked there).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(filesex)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/scenario)).
:- use_module(library(qgolog/blocks/situation_tree)).
:- use_module(library(qgolog/blocks/tables)).
:- use_module(library(qgolog/figures/svg)).
:- use_module(library(qgolog/figures/membership)).
:- use_module(library(qgolog/figures/scenario)).
:- use_module(library(qgolog/figures/tree_figure)).
:- use_module(library(qgolog/figures/trace)).
:- autoload(library(qgolog/blocks/solve), [solve/2]).

%!  write_paper_figures(+Dir) is det.
%
%   Write the paper's three figures and the belief traces of its Tables
%   3-5 into Dir (created if needed): `fig1_scenario.svg`,
%   `fig2_tree.svg`, `fig3_membership.svg`, `trace_table3.svg`,
%   `trace_table4.svg`, `trace_table5.svg`.

write_paper_figures(Dir) :-
    must_be(atomic, Dir),
    make_directory_path(Dir),
    paper_scale(Scale),
    paper_scenario(table3, T3),
    paper_scenario(table5, T5),
    directory_file_path(Dir, 'fig1_scenario.svg', F1),
    scenario_figure(T3, [], F1),
    directory_file_path(Dir, 'fig2_tree.svg', F2),
    tree_figure(T5, [depth(2)], F2),
    directory_file_path(Dir, 'fig3_membership.svg', F3),
    membership_figure(Scale, F3),
    forall(member(T, [table3, table4, table5]),
           ( paper_scenario(T, R),
             format(atom(Base), 'trace_~w.svg', [T]),
             directory_file_path(Dir, Base, F),
             trace_figure(R, [], F) )).

%!  membership_figure(+Scale, +File) is det.

membership_figure(Scale, File) :-
    svg_to_file(File, membership_writer(Scale)).

membership_writer(Scale, Out) :-
    write_membership_svg(Out, Scale).

%!  scenario_figure(+Request:dict, +Options:list, +File) is det.
%
%   The scenario figure of the initial counts of Request (only `initial`
%   and, optionally, `scale` and `goal` are used).  Options are those of
%   write_scenario_svg/4.

scenario_figure(Request, Options, File) :-
    figure_svg(scenario, Request-Options, SVG),
    write_svg_file(File, SVG).

%!  tree_figure(+Request:dict, +Options:list, +File) is det.
%
%   The tree of situations of Request; Options as for
%   scenario_situation_tree/4 (depth(D), plan(P), focus(F), expand(E)).

tree_figure(Request, Options, File) :-
    figure_svg(tree, Request-Options, SVG),
    write_svg_file(File, SVG).

%!  trace_figure(+Request:dict, +Options:list, +File) is det.
%
%   Solve Request with a trace and plot it; Options as for
%   write_trace_svg/3 (of(goal) or of(main)).

trace_figure(Request, Options, File) :-
    figure_svg(trace, Request-Options, SVG),
    write_svg_file(File, SVG).

%!  figure_svg(+Kind, +Spec, -SVG:string) is det.
%
%   SVG is the figure Kind (membership, scenario, tree, trace) as a
%   string.  Spec is a scale for `membership` and `Request-Options` for
%   the others.
%
%   @error domain_error(figure, Kind) for an unknown kind.

figure_svg(membership, Scale, SVG) :-
    !,
    with_output_to(string(SVG), write_membership_svg(current_output, Scale)).
figure_svg(scenario, Request-Options, SVG) :-
    !,
    scenario_parts(Request, Scale, Counts, Goal),
    (   Goal == []
    ->  Options1 = Options
    ;   Options1 = [goal(Goal)|Options]
    ),
    with_output_to(string(SVG),
                   write_scenario_svg(current_output, Scale, Counts, Options1)).
figure_svg(tree, Request-Options, SVG) :-
    !,
    scenario_situation_tree(Request, Options, Scale, Tree),
    with_output_to(string(SVG), write_tree_svg(current_output, Scale, Tree)).
figure_svg(trace, Request-Options, SVG) :-
    !,
    check_request(Request, Checked),
    solve(Checked.put(trace, true), Result),
    scale_quality_names(Checked.scale, Names),
    with_output_to(string(SVG),
                   write_trace_svg(current_output, Result, [qualities(Names)|Options])).
figure_svg(Kind, _, _) :-
    domain_error(figure, Kind).

%   The scenario figure needs no goal: check only what it uses.
scenario_parts(Request, Scale, Counts, Goal) :-
    (   get_dict(goal, Request, _)
    ;   get_dict(goal_counts, Request, _)
    ),
    !,
    check_request(Request, Checked),
    Scale = Checked.scale,
    Counts = Checked.initial,
    Goal = Checked.goal.
scenario_parts(Request, Scale, Counts, []) :-
    length(Request.initial, N),
    length(Goal, N),
    maplist(=(zero), Goal),
    check_request(Request.put(goal, Goal), Checked),
    Scale = Checked.scale,
    Counts = Checked.initial.

write_svg_file(File, SVG) :-
    setup_call_cleanup(open(File, write, Out, [encoding(utf8)]),
                       write(Out, SVG),
                       close(Out)).
