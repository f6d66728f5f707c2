:- module(qgolog_cli_experiment,
          [ cmd_experiment/1            % +Argv
          ]).

/** <module> qgolog experiment: exact success rates over all scenarios

    qgolog experiment success [--model paper|interval|probability]
                              [--planner optimal|search|brute|online|robust]
                              [--columns 5] [--max 12] [--width 4]
                              [--goals all|N] [--seed S] [--jobs J]
                              [--format text|json|csv] [--plot out.svg]
    qgolog experiment granularity --widths 2,3,4,6 [--columns 3] [--max 12]
                              [--goals all|N] [...] [--plot granularity.svg]

See docs/EXPERIMENTS.md.  Progress goes to stderr, results to stdout.
*/

:- use_module(library(qgolog/experiments/success)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/granularity)).
:- use_module(library(qgolog/experiments/report)).
:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(qgolog/figures/svg)).
:- use_module(library(qgolog/cli/qgolog)).

opt_type(model,    model,    atom).
opt_type(planner,  planner,  atom).
opt_type(columns,  columns,  integer).
opt_type(max,      max,      integer).
opt_type(width,    width,    integer).
opt_type(widths,   widths,   atom).
opt_type(goals,    goals,    atom).
opt_type(seed,     seed,     integer).
opt_type(jobs,     jobs,     integer).
opt_type(format,   format,   atom).
opt_type(plot,     plot,     file(write)).
opt_type(progress, progress, boolean).

opt_help(help(usage), " experiment success|granularity [options]").
opt_help(model,    "Belief model: paper (default), interval or probability").
opt_help(planner,  "paper model: optimal (default), search, brute, online; exact models: robust").
opt_help(columns,  "Number of columns (default 5; granularity: 3)").
opt_help(max,      "Largest true count of a column (default 12)").
opt_help(width,    "Counts per quality above zero; must divide --max (default 4)").
opt_help(widths,   "granularity: the widths to compare, e.g. 2,3,4,6 (default 2,3,4,6)").
opt_help(goals,    "all (default, exact) or N goal vectors sampled with --seed").
opt_help(seed,     "Seed of the goal sample (default 1)").
opt_help(jobs,     "Worker threads (default 2)").
opt_help(format,   "Output: text (default), json or csv").
opt_help(plot,     "Also write an SVG chart to this file").
opt_help(progress, "Show progress on stderr (default: on a terminal, or when the run takes over 10 s; --no-progress never)").

%!  cmd_experiment(+Argv:list(atom)) is det.
%
%   @error qgolog(cli(Message)) for a missing or unknown experiment;
%   qgolog(bad_setting(What, Value)) for a bad flag value.

cmd_experiment(Argv) :-
    argv_options(Argv, Positional, Options, []),
    (   Positional = [Name]
    ->  true
    ;   Positional == []
    ->  cli_fail("Name the experiment: qgolog experiment success|granularity [options].")
    ;   fail_with("experiment takes one experiment name (got ~w).", [Positional])
    ),
    option(format(Format), Options, text),
    (   memberchk(Format, [text, json, csv])
    ->  true
    ;   fail_with("Unknown format ~q (known: text, json, csv).", [Format])
    ),
    (   option(progress(P), Options)
    ->  Progress = P
    ;   Progress = auto
    ),
    run_experiment(Name, Format, [progress(Progress)], Options).

run_experiment(success, Format, RunOptions, Options) :-
    !,
    setting_options(Options, 5, SettingOptions),
    experiment_setting(SettingOptions, Setting),
    success_experiment(Setting, RunOptions, Result),
    success_report(Format, Result, current_output),
    write_plot(Options, success_svg(Result)).
run_experiment(granularity, Format, RunOptions, Options) :-
    !,
    (   option(width(_), Options)
    ->  cli_fail("granularity compares several widths: give them with --widths 2,3,4,6.")
    ;   true
    ),
    option(widths(Text), Options, '2,3,4,6'),
    parse_widths(Text, Widths),
    setting_options(Options, 3, SettingOptions),
    granularity_experiment(SettingOptions, Widths, RunOptions, Results),
    granularity_report(Format, Results, current_output),
    write_plot(Options, granularity_svg(Results)).
run_experiment(Name, _, _, _) :-
    fail_with("Unknown experiment ~q (known: success, granularity).", [Name]).

setting_options(Options, DefaultColumns, SettingOptions) :-
    option(columns(C), Options, DefaultColumns),
    include([O]>>( functor(O, N, 1),
                   memberchk(N, [max, width, goals, seed, jobs, model, planner])
                 ), Options, Rest),
    SettingOptions = [columns(C)|Rest].

fail_with(Format, Args) :-
    format(string(Message), Format, Args),
    cli_fail(Message).

write_plot(Options, Writer) :-
    (   option(plot(File), Options)
    ->  cli_output_file(File),
        svg_to_file(File, Writer),
        format(user_error, "Plot written to ~w~n", [File])
    ;   true
    ).
