:- module(qgolog_cli_beliefs,
          [ cmd_beliefs/1               % +Argv
          ]).

/** <module> qgolog beliefs: Table 1 for a column first seen with N blocks

    qgolog beliefs --count 11 [--format text|json|markdown|latex] [--scale FILE]
*/

:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/blocks/tables)).
:- use_module(library(qgolog/cli/render)).
:- use_module(library(qgolog/cli/qgolog)).
:- use_module(library(qgolog/cli/cmd_solve), [scale_option/2]).

opt_type(count,  count,  nonneg).
opt_type(format, format, oneof([text, json, markdown, latex])).
opt_type(scale,  scale,  file(read)).

opt_help(help(usage), " beliefs --count N [--format text|json|markdown|latex] [--scale FILE]").
opt_help(count,  "The number of blocks the column had when the robot saw it").
opt_help(format, "Output format (default text)").
opt_help(scale,  "A scale JSON file (default: the paper's)").

%!  cmd_beliefs(+Argv:list(atom)) is det.

cmd_beliefs(Argv) :-
    argv_options(Argv, Positional, Options, []),
    (   Positional == []
    ->  true
    ;   cli_fail(format("beliefs takes no positional arguments (got ~w).", [Positional]))
    ),
    (   option(count(Count), Options)
    ->  true
    ;   cli_fail("Give the count with --count N.")
    ),
    scale_option(Options, Scale),
    belief_table(Scale, Count, Table),
    option(format(Format), Options, text),
    (   Format == json
    ->  table_json(Table, Dict),
        json_write_dict(current_output, Dict, [width(0)]),
        nl
    ;   render_table(Format, 1, Table, current_output)
    ).
