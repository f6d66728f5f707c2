:- module(test_figures_hardening, []).

/*  Issue 13, the figures: trace lines lie exactly on their values (no
    offsets), the main belief is a step plot, both plots have a y-axis
    title and the qualities' colours; the tree figure numbers its
    columns, explains "+16", is as wide as its title and legend and has
    the proportions of a page; PNG and PDF are written where a converter
    is installed.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(sgml)).
:- use_module(library(xpath)).
:- use_module(library(readutil)).
:- use_module(library(qgolog/figures/figures)).
:- use_module(library(qgolog/figures/svg)).
:- use_module(library(qgolog/figures/convert)).
:- use_module(cli_capture).

svg_dom(SVG, DOM) :-
    setup_call_cleanup(open_string(SVG, In),
                       load_structure(In, DOM, [dialect(xml), space(remove)]),
                       close(In)).

table5(_{initial:[5,3,0,7,10], goal:[large,zero,small,small,large]}).

trace_dom(Of, DOM) :-
    table5(R),
    figure_svg(trace, R-[of(Of)], SVG),
    svg_dom(SVG, DOM).

%   The polylines' points, as lists of X-Y.
polylines(DOM, Lines) :-
    findall(Points,
            ( xpath(DOM, //polyline(@points), Text),
              split_string(Text, " ", " ", Pairs0),
              exclude(==(""), Pairs0, Pairs),
              maplist([P, X-Y]>>( split_string(P, ",", "", [XS, YS]),
                                  number_string(X, XS), number_string(Y, YS) ),
                      Pairs, Points) ),
            Lines).

%   The y of the grid line (and label) of a tick.
tick_y(DOM, Label, Y) :-
    once(xpath(DOM, //text(@y=YT, text), Label)),
    atom_number(YT, Y0),
    Y is Y0 - 4.

attr_number(A, N) :-
    (   number(A) -> N = A ; atom_number(A, N) ).

:- begin_tests(figures_hardening).

%   Table 5's goal degrees: column 5 (goal large, seen large) stays at 1,
%   column 3 (goal small, seen zero) starts at 0.  Their lines must lie
%   on the ticks 1 and 0, not beside them.
test(trace_values_not_offset) :-
    trace_dom(goal, DOM),
    tick_y(DOM, '1', Y1),
    tick_y(DOM, '0', Y0),
    polylines(DOM, Lines),
    assertion(length(Lines, 5)),
    nth1(5, Lines, L5),
    assertion(forall(member(_-Y, L5), abs(Y - Y1) < 0.01)),
    nth1(3, Lines, [_-Y3|_]),
    assertion(abs(Y3 - Y0) < 0.01).

test(trace_main_is_step_plot) :-
    trace_dom(main, DOM),
    polylines(DOM, Lines),
    assertion(length(Lines, 5)),
    forall(member(L, Lines),
           assertion(\+ ( nextto(X1-Y1, X2-Y2, L),
                          abs(X1 - X2) > 0.01, abs(Y1 - Y2) > 0.01 ))),
    % column 1 goes medium -> large: its line reaches the Large tick
    % and never passes above it
    tick_y(DOM, 'Large', YL),
    nth1(1, Lines, L1),
    aggregate_all(min(Y), member(_-Y, L1), Min),
    assertion(abs(Min - YL) < 0.01).

test(trace_y_axis_titles) :-
    trace_dom(main, DM),
    assertion(xpath(DM, //text(text), 'main belief')),
    trace_dom(goal, DG),
    assertion(xpath(DG, //text(text), 'degree of the goal quality')).

test(trace_quality_colours) :-
    trace_dom(main, DOM),
    forall(nth0(I, ['Zero', 'Small', 'Medium', 'Large'], Q),
           ( quality_colour(I, C),
             assertion(xpath(DOM, //text(@fill=C, text), Q)) )).

test(tree_column_numbers_and_legend) :-
    table5(R),
    figure_svg(tree, R-[depth(2)], SVG),
    svg_dom(SVG, DOM),
    forall(between(1, 5, I),
           ( atom_number(A, I),
             assertion(xpath(DOM, //text(@'font-size'='9', text), A)) )),
    assertion(( xpath(DOM, //text(text), T),
                sub_atom(T, _, _, _, '+k: k more possible moves') )).

%   The plan's red edges are drawn before every move label, so none
%   hides a label (Table 5's "4->1" under the red "2->1" edge).
test(tree_labels_over_edges) :-
    table5(R),
    figure_svg(tree, R-[depth(2)], SVG),
    sub_string(SVG, LastPath, _, _, "<path"),
    \+ ( sub_string(SVG, P2, _, _, "<path"), P2 > LastPath ),
    sub_string(SVG, FirstLabel, _, _, "&#8594;"),
    !,
    assertion(FirstLabel > LastPath).

%   Before a plan is marked only the root is expanded; the figure is
%   still as wide as its title and its note.
test(tree_wide_enough_without_plan) :-
    table5(R),
    figure_svg(tree, R-[depth(1), plan([])], SVG),
    svg_dom(SVG, DOM),
    DOM = [element(svg, Attrs, _)],
    memberchk(width=WA, Attrs),
    attr_number(WA, W),
    once(xpath(DOM, //text(@'font-size'='15', text), Title)),
    atom_length(Title, TL),
    assertion(W >= 34 + TL * 8.5),
    once(( xpath(DOM, //text(@'font-size'='11', text), Note),
           sub_atom(Note, 0, _, _, 'Bars:') )),
    atom_length(Note, NL),
    assertion(W >= 34 + NL * 6).

%   Three levels of Table 5 (every move of 5 columns): taller than wide
%   no more than an A4 page (sqrt 2).
test(tree_page_proportions) :-
    table5(R),
    figure_svg(tree, R-[depth(3)], SVG),
    svg_dom(SVG, [element(svg, Attrs, _)]),
    memberchk(width=WA, Attrs),
    memberchk(height=HA, Attrs),
    attr_number(WA, W),
    attr_number(HA, H),
    assertion(H / W =< sqrt(2)).

test(png_and_pdf, [condition(svg_converter(_))]) :-
    forall(member(Ext-Magic, [png-[0x89, 0'P, 0'N, 0'G], pdf-[0'%, 0'P, 0'D, 0'F]]),
           ( tmp_file(fig, F0),
             file_name_extension(F0, Ext, F),
             cli_run([figure, tree, '--scenario', 'scenarios/table5.json', '--out', F], Status, _),
             assertion(Status == 0),
             read_file_to_codes(F, Codes, [type(binary)]),
             assertion(prefix(Magic, Codes)),
             delete_file(F) )).

test(paper_figures_beside, [condition(svg_converter(_))]) :-
    tmp_file(figs, Dir),
    cli_run([paper, '--figures', Dir], 0, _),
    directory_files(Dir, Files),
    forall(member(Ext, [svg, png, pdf]),
           ( include({Ext}/[F]>>file_name_extension(_, Ext, F), Files, Of),
             assertion(length(Of, 6)) )),
    delete_directory_and_contents(Dir).

test(other_format_refused) :-
    cli_run([figure, membership, '--out', '/tmp/qgolog-membership.jpg'], Status, _, Err),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "a figure is written as .svg, .png or .pdf")).

:- end_tests(figures_hardening).
