:- module(qgolog_cli_paper,
          [ cmd_paper/1                 % +Argv
          ]).

/** <module> qgolog paper: the paper's Tables 1-5, recomputed

    qgolog paper [--format text|json|markdown|latex] [--planner search|optimal]
                 [--figures DIR]

Nothing is stored: Tables 1 and 2 come from the belief model, Tables 3-5
from planning the paper's scenarios and running the plans in the simulated
world.
*/

:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/blocks/tables)).
:- use_module(library(qgolog/cli/render)).
:- use_module(library(qgolog/cli/qgolog)).

opt_type(format,  format,  oneof([text, json, markdown, latex])).
opt_type(planner, planner, oneof([search, optimal])).
opt_type(figures, figures, atom).

opt_help(help(usage), " paper [--format text|json|markdown|latex] [--planner search|optimal] [--figures DIR]").
opt_help(format,  "Output format (default text)").
opt_help(planner, "Planner for Tables 3-5 (default search, the paper's)").
opt_help(figures, "Also write the paper's figures into DIR (made if missing): SVG, and PNG and PDF beside them when rsvg-convert or inkscape is installed").

%!  cmd_paper(+Argv:list(atom)) is det.

cmd_paper(Argv) :-
    argv_options(Argv, Positional, Options, []),
    (   Positional == []
    ->  true
    ;   cli_fail(format("paper takes no positional arguments (got ~w).", [Positional]))
    ),
    option(format(Format), Options, text),
    option(planner(Planner), Options, search),
    paper_tables(Planner, Tables),
    print_tables(Format, Tables),
    (   option(figures(Dir), Options)
    ->  (   exists_file(Dir)
        ->  cli_fail(format("Cannot write figures into ~w: it is a file, not a directory.", [Dir]))
        ;   catch(make_directory_path(Dir), _,
                  cli_fail(format("Cannot make the directory ~w for the figures.", [Dir])))
        ),
        use_module(library(qgolog/figures/figures)),
        qgolog_figures:write_paper_figures(Dir),
        use_module(library(qgolog/figures/convert)),
        (   qgolog_figures_convert:svg_converter(Tool)
        ->  convert_figures(Dir),
            format(user_error, "Figures written to ~w (SVG; PNG and PDF made by ~w)~n", [Dir, Tool])
        ;   format(user_error, "Figures written to ~w (SVG only: install rsvg-convert, Debian package librsvg2-bin, for PNG and PDF)~n", [Dir])
        )
    ;   true
    ).

%   A PNG and a PDF beside every SVG of Dir.
convert_figures(Dir) :-
    directory_files(Dir, Entries0),
    msort(Entries0, Entries),
    forall(( member(E, Entries),
             file_name_extension(Base, svg, E) ),
           ( directory_file_path(Dir, E, Svg),
             forall(member(Ext, [png, pdf]),
                    ( file_name_extension(Base, Ext, Name),
                      directory_file_path(Dir, Name, Out),
                      qgolog_figures_convert:svg_convert(Svg, Ext, Out) )) )).

print_tables(json, [T1, table2(T2s), T3, T4, T5]) :-
    !,
    table_json(T1, J1),
    maplist(table_json, T2s, J2),
    maplist(table_json, [T3, T4, T5], [J3, J4, J5]),
    json_write_dict(current_output,
                    _{table1:J1, table2:J2, table3:J3, table4:J4, table5:J5},
                    [width(0)]),
    nl.
print_tables(Format, [T1, table2(T2s), T3, T4, T5]) :-
    render_table(Format, 1, T1, current_output),
    table2_caption(Format),
    forall(nth1(I, T2s, T), (   Format == text
                            ->  render_table(Format, '2', T, current_output)
                            ;   render_table(Format, 2-I, T, current_output)
                            )),
    foldl(print_run(Format), [T3, T4, T5], 3, _).

table2_caption(text) :-
    !,
    format("Table 2. Belief fluents table for four different initial states (12, 11, 10 and 9 blocks):~n~n").
table2_caption(_).

print_run(Format, Table, N, N1) :-
    render_table(Format, N, Table, current_output),
    Table = table(_, _, _, _, Result),
    plan_text(Result.plan, PlanText),
    (   Format == latex
    ->  format("%% plan (~w moves): ~w~n~n", [Result.moves, PlanText])
    ;   format("Plan (~w moves): ~w~n~n", [Result.moves, PlanText])
    ),
    N1 is N + 1.
