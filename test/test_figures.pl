:- module(test_figures, []).

/*  Tests of the SVG figures and the situation tree: every figure is
    well-formed XML with an <svg> root, shows what it should, and the
    `figure` command writes files and rejects bad input with status 2.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(sgml)).
:- use_module(library(xpath)).
:- use_module(library(filesex)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/situation_tree)).
:- use_module(library(qgolog/figures/figures)).
:- use_module(library(qgolog/figures/membership)).
:- use_module(library(qgolog/figures/tree_figure)).
:- use_module(library(qgolog/cli/qgolog)).

svg_dom(SVG, DOM) :-
    setup_call_cleanup(open_string(SVG, In),
                       load_structure(In, DOM, [dialect(xml), space(remove)]),
                       close(In)),
    DOM = [element(svg, Attrs, _)],
    memberchk(xmlns='http://www.w3.org/2000/svg', Attrs).

file_dom(File, DOM) :-
    load_structure(File, DOM, [dialect(xml), space(remove)]),
    DOM = [element(svg, _, _)].

count_elements(DOM, Name, N) :-
    aggregate_all(count, xpath(DOM, //Name, _), N).

tmp_svg(Base, File) :-
    tmp_file(Base, F0),
    file_name_extension(F0, svg, File).

:- begin_tests(situation_tree).

test(root_children_in_lexical_order) :-
    paper_scale(S),
    situation_tree(S, [medium,small,zero,medium,large], [large,zero,small,small,large],
                   [depth(1)], T),
    maplist([C, A]>>get_dict(action, C, A), T.children, Actions),
    % column 3 is believed zero, so it gives nothing: 4 givers x 4 takers
    length(Actions, 16),
    Actions = [[1,2],[1,3],[1,4],[1,5],[2,1]|_],
    assertion(\+ memberchk([3,1], Actions)),
    assertion(T.elided == 0).

test(beliefs_after_a_move) :-
    paper_scale(S),
    situation_tree(S, [medium,small], [small,medium], [depth(1)], T),
    T.children = [C12, C21],
    assertion(C12.action == [1,2]),
    assertion(C12.beliefs == [pb(7,medium), pb(5,small)]),
    assertion(C21.beliefs == [pb(9,medium), pb(3,small)]),
    C12.degrees = [D1|_],
    assertion(memberchk(small-(1r4), D1)).

test(plan_path_marked_and_expanded) :-
    paper_scale(S),
    situation_tree(S, [medium,small,zero,medium,large], [large,zero,small,small,large],
                   [depth(2), plan([move(2,1), move(2,1)])], T),
    assertion(T.on_plan == true),
    include([C]>>get_dict(on_plan, C, true), T.children, [P1]),
    assertion(P1.path == [[2,1]]),
    length(P1.children, 16),
    include([C]>>get_dict(on_plan, C, true), P1.children, [P2]),
    assertion(P2.path == [[2,1],[2,1]]),
    % nodes off the path are not expanded
    T.children = [First|_],
    assertion(First.children == []),
    assertion(First.elided > 0).

test(expand_all) :-
    paper_scale(S),
    situation_tree(S, [medium,small], [small,medium], [depth(2), expand(all)], T),
    forall(member(C, T.children), ( length(C.children, N), N >= 1 )).

test(goal_met_strict) :-
    paper_scale(S),
    situation_tree(S, [medium], [medium], [depth(0)], T),
    assertion(T.goal_met == [true]).

test(bad_depth, [error(domain_error(tree_depth, 9))]) :-
    paper_scale(S),
    situation_tree(S, [small], [small], [depth(9)], _).

test(bad_plan, [error(type_error(move, foo))]) :-
    paper_scale(S),
    situation_tree(S, [small], [small], [plan([foo])], _).

:- end_tests(situation_tree).

:- begin_tests(figures).

test(membership_paper) :-
    paper_scale(S),
    figure_svg(membership, S, SVG),
    svg_dom(SVG, DOM),
    count_elements(DOM, polyline, 4),
    assertion(xpath(DOM, //text(text), 'Medium')),
    membership_curves(S, Curves),
    memberchk(curve(large, triangular, LP), Curves),
    assertion(memberchk(9-(1r4), LP)),
    assertion(memberchk(12-1, LP)).

test(membership_unequal_scale_is_crisp) :-
    S = scale{name:odd, qualities:[q(zero,0,0), q(small,1,2), q(big,3,7)]},
    membership_curves(S, Curves),
    assertion(Curves = [curve(zero, crisp, _)|_]),
    figure_svg(membership, S, SVG),
    svg_dom(SVG, _).

test(scenario) :-
    figure_svg(scenario, _{initial:[7,2,0,11,6]}-[], SVG),
    svg_dom(SVG, DOM),
    % 26 blocks plus robot and table rectangles
    count_elements(DOM, rect, N),
    assertion(N >= 26 + 3),
    assertion(xpath(DOM, //text(text), 'Large')).

test(scenario_with_goal) :-
    figure_svg(scenario, _{initial:[7,2], goal:[s,m]}-[], SVG),
    svg_dom(SVG, DOM),
    assertion(xpath(DOM, //text(text), goal)).

test(scenario_bad_count, [error(qgolog(bad_scenario(request, above_top(initial, 13, 12))))]) :-
    figure_svg(scenario, _{initial:[13]}-[], _).

test(tree) :-
    figure_svg(tree, _{initial:[5,3,0,7,10], goal:[l,z,s,s,l]}-[depth(2), plan([[2,1],[2,1]])], SVG),
    svg_dom(SVG, DOM),
    aggregate_all(count, xpath(DOM, //g(@class=situation), _), N),
    assertion(N =:= 1 + 16 + 16),
    assertion(xpath(DOM, //g(@'data-path'='2-1,2-1'), _)).

test(tree_with_solved_plan) :-
    figure_svg(tree, _{initial:[7,2,0,11,6], goal:[s,s,m,m,s]}-[depth(1)], SVG),
    svg_dom(SVG, DOM),
    % the first move of the paper's Table 3 plan is move(1,2)
    assertion(xpath(DOM, //g(@'data-path'='1-2'), _)).

test(path_text) :-
    path_text([[1,3],[2,1]], T),
    assertion(T == '1-3,2-1'),
    path_text(P, '1-3,2-1'),
    assertion(P == [[1,3],[2,1]]),
    path_text(R, ''),
    assertion(R == []).

test(trace_goal_and_main) :-
    figure_svg(trace, _{initial:[5,3,0,7,10], goal:[l,z,s,s,l]}-[], SVG),
    svg_dom(SVG, DOM),
    count_elements(DOM, polyline, 5),
    figure_svg(trace, _{initial:[5,3,0,7,10], goal:[l,z,s,s,l]}-[of(main)], SVG2),
    svg_dom(SVG2, DOM2),
    assertion(xpath(DOM2, //text(text), 'Large')).

test(text_is_escaped) :-
    with_output_to(string(S),
                   qgolog_figures_svg:svg_text(current_output, 1, 2, [], 'a<b & "c"')),
    assertion(sub_string(S, _, _, _, "a&lt;b &amp; &quot;c&quot;")).

test(unknown_kind, [error(domain_error(figure, pie))]) :-
    figure_svg(pie, x, _).

test(paper_figures) :-
    tmp_file(figs, Dir),
    write_paper_figures(Dir),
    directory_files(Dir, Entries),
    include([E]>>file_name_extension(_, svg, E), Entries, SVGs0),
    msort(SVGs0, SVGs),
    assertion(SVGs == ['fig1_scenario.svg', 'fig2_tree.svg', 'fig3_membership.svg',
                       'trace_table3.svg', 'trace_table4.svg', 'trace_table5.svg']),
    forall(member(E, SVGs),
           ( directory_file_path(Dir, E, F),
             file_dom(F, _) )),
    delete_directory_and_contents(Dir).

:- end_tests(figures).

%   Run the CLI with its error messages kept from the test output.
:- dynamic quiet/0.
:- multifile user:message_hook/3.
user:message_hook(_, error, _) :-
    test_figures:quiet.

quietly_main(Argv, Status) :-
    setup_call_cleanup(assertz(quiet),
                       qgolog_main(Argv, Status),
                       retractall(quiet)).

:- begin_tests(figure_command).

test(membership_file) :-
    tmp_svg(m, F),
    qgolog_main([figure, membership, '--out', F], Status),
    assertion(Status == 0),
    file_dom(F, _),
    delete_file(F).

test(tree_file) :-
    tmp_svg(t, F),
    qgolog_main([figure, tree, '--initial', '5,3,0,7,10', '--goal', 'L,Z,S,S,L',
                 '--depth', '1', '--out', F], Status),
    assertion(Status == 0),
    file_dom(F, _),
    delete_file(F).

test(trace_file_from_scenario) :-
    tmp_svg(tr, F),
    module_property(test_figures, file(Me)),
    file_directory_name(Me, TestDir),
    directory_file_path(TestDir, '../scenarios/table5.json', Scenario),
    qgolog_main([figure, trace, '--scenario', Scenario, '--out', F], Status),
    assertion(Status == 0),
    file_dom(F, _),
    delete_file(F).

test(bad_input_exits_2) :-
    tmp_svg(b, F),
    quietly_main([figure, pie, '--out', F], S1),
    quietly_main([figure, tree, '--initial', '5,3', '--out', F], S2),
    quietly_main([figure, membership], S3),
    quietly_main([figure, membership, '--out', F, '--bogus'], S4),
    quietly_main([figure, tree, '--initial', '5,3', '--goal', 'L,Q', '--out', F], S5),
    assertion([S1,S2,S3,S4,S5] == [2,2,2,2,2]),
    assertion(\+ exists_file(F)).

:- end_tests(figure_command).
