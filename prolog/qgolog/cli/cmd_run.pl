:- module(qgolog_cli_run,
          [ cmd_run/1,                  % +Argv
            term_lines/3                % +File, +What, -Terms
          ]).

/** <module> qgolog run: execute a procedure of a domain file

    qgolog run domains/counter.pl
    qgolog run FILE [--proc P] [--vanilla] [--sensing F] [--exog F]
    qgolog run FILE --offline [--max-depth N] [--max-nodes N]
    qgolog run FILE --trace [--model paper|interval|probability]

By default the procedure (main) runs online, as IndiGolog's main
interpreter runs it (qgolog_golog_interpreter): one transition at a time,
committed, final checked before each step; `--vanilla` is
indigolog_plain.pl's order.  Each executed action is printed on a line of
its own with write/1, as IndiGolog prints it.  `--offline` searches the
whole program first (breadth-first, the shortest execution) and prints
it.  `--trace` prints, after the actions, the state after every step:
for a graded domain the belief table of every graded quantity
(qgolog_cli_graded_trace), else the fluents each step changed; with
`--format json` as the key `trace`.  `--model M` loads a graded domain
with the belief model M whatever its graded_model/1 says.

Exit status: 0 when the program ended; 1 when it cannot go on
("no execution" on stderr, after the actions executed), when it aborted
or when a bound stopped it (a search's bound names the flag that raises
it); 2 for bad input (a flag, a domain file, a
sensing or exogenous file, an outcome missing, a program that loops
without acting), with one sentence on stderr.
*/

:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/qbelief/graded), [with_graded_model/2]).   % graded declarations (hook)
:- use_module(library(qgolog/qbelief/graded_beliefs), [graded_quantities/2]).
:- use_module(library(qgolog/cli/graded_trace)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/search)).
:- use_module(library(qgolog/golog/trans)).
:- use_module(library(qgolog/golog/interpreter)).
:- use_module(library(qgolog/golog/device)).
:- use_module(library(qgolog/cli/qgolog)).

:- multifile prolog:message//1.

opt_type(proc,           proc,           atom).
opt_type(format,         format,         oneof([text, json])).
opt_type(vanilla,        vanilla,        boolean).
opt_type(offline,        offline,        boolean).
opt_type(sensing,        sensing,        file).
opt_type(exog,           exog,           file).
opt_type(device,         device,         atom).
opt_type(device_timeout, device_timeout, number).
opt_type(max_depth,      max_depth,      nonneg).
opt_type(max_nodes,      max_nodes,      between(1, inf)).
opt_type(max_steps,      max_steps,      nonneg).
opt_type(seed,           seed,           nonneg).
opt_type(trace,          trace,          boolean).
opt_type(model,          model,          oneof([paper, interval, probability])).

opt_help(help(usage), " run DOMAIN_FILE [--proc NAME] [--vanilla] [--sensing FILE] [--exog FILE] [--device CMD] [--offline] [--format text|json] [--max-nodes N] [--max-steps N] [--max-depth N] [--seed N] [--trace] [--model M]").
opt_help(proc,           "The procedure to run (default main); may have arguments, e.g. 'reach(7)'").
opt_help(format,         "Output format: text (one action per line, default) or json").
opt_help(vanilla,        "IndiGolog's plain interpreter (indigolog_plain.pl): a step is preferred to ending").
opt_help(offline,        "Search the whole program first (shortest execution), then print it").
opt_help(sensing,        "The outcomes of the sensing actions, in order, one term per line (a trailing full stop is allowed)").
opt_help(exog,           "Exogenous actions, one per line: after(N, Action) happens after the Nth action").
opt_help(device,         "A device program that executes the actions (JSON lines, see docs/ENGINE.md); no shell").
opt_help(device_timeout, "Seconds to wait for each device answer (default 5)").
opt_help(max_depth,      "With --offline: longest execution to look for, in actions (default: none)").
opt_help(max_nodes,      "Most configurations one search may expand (default 1000000)").
opt_help(max_steps,      "Most actions an online run may do (default 100000)").
opt_help(seed,           "Seed of the random choices (rndet, rconc, rpi; default 1)").
opt_help(trace,          "After the run, the state after every step: for a graded domain the belief table of each graded quantity (docs/GRADED.md), else the fluents that changed").
opt_help(model,          "Belief model of a graded domain: paper, interval or probability (overrides its graded_model/1)").

%!  cmd_run(+Argv:list(atom)) is det.
%
%   Run the `run` subcommand.
%
%   @throws qgolog_exit(1) when the program cannot go on, aborted or
%   was stopped by a bound; error terms for bad input.

cmd_run(Argv) :-
    argv_options(Argv, Positional, Options, []),
    (   Positional = [File]
    ->  true
    ;   Positional == []
    ->  cli_fail("run needs a domain file: qgolog run DOMAIN_FILE [--proc NAME].")
    ;   format(string(Msg), "run takes one domain file (got ~w).", [Positional]),
        cli_fail(Msg)
    ),
    flags_compatible(Options),
    option(proc(ProcText), Options, main),
    option(format(Format), Options, text),
    option(seed(Seed), Options, 1),
    set_random(seed(Seed)),
    (   option(model(Model), Options)
    ->  with_graded_model(Model, domain_load(File, Domain)),
        graded_quantities(Domain, Qs),
        (   Qs == []
        ->  format(string(Msg), "--model applies to graded domains, and ~w declares no graded quantity.", [File]),
            cli_fail(Msg)
        ;   true
        )
    ;   domain_load(File, Domain)
    ),
    procedure_call(Domain, ProcText, Call),
    option(trace(Trace), Options, false),
    How = how(Format, Trace, Domain),
    (   option(offline(true), Options)
    ->  offline_run(Domain, Call, Options, How)
    ;   online_run(Domain, Call, Options, How)
    ).

%   --offline searches with QGolog's own order and executes nothing, so
%   the online flags make no sense with it; one outcome source at a time.
flags_compatible(Options) :-
    (   option(offline(true), Options),
        member(F, [vanilla(true), sensing(_), exog(_), device(_), max_steps(_)]),
        option(F, Options)
    ->  functor(F, Name, _),
        atomic_list_concat(Parts, '_', Name),
        atomic_list_concat(Parts, '-', Flag),
        format(string(Msg), "--~w cannot be combined with --offline (which searches the whole program and executes nothing).", [Flag]),
        cli_fail(Msg)
    ;   option(device(_), Options),
        option(sensing(_), Options)
    ->  cli_fail("--sensing and --device cannot be combined: the device gives the sensing outcomes.")
    ;   option(max_depth(_), Options),
        \+ option(offline(true), Options)
    ->  cli_fail("--max-depth is a bound of --offline; online, bound the run with --max-steps.")
    ;   true
    ).

                 /*******************************
                 *            OFFLINE           *
                 *******************************/

offline_run(Domain, Call, Options, How) :-
    option(max_nodes(MaxNodes), Options, 1000000),
    (   option(max_depth(D), Options)
    ->  Depth = [max_depth(D)]
    ;   Depth = []
    ),
    search_program(Domain, Call, [max_nodes(MaxNodes)|Depth], Result),
    offline_report(Result, How).

offline_report(found(Actions, State, _), How) :-
    findall(action(A), member(A, Actions), Events),
    report(How, Actions, Events, final, State).
offline_report(no_execution(_), how(Format, _, _)) :-
    (   Format == json
    ->  json_report([], [], stuck, none)
    ;   true
    ),
    format(user_error, "no execution~n", []),
    throw(qgolog_exit(1)).
offline_report(bound_reached(Stats), how(Format, _, _)) :-
    (   Format == json
    ->  json_report([], [], bound, none)
    ;   true
    ),
    Stats.bound =.. [Name, N],
    atomic_list_concat(Parts, '_', Name),
    atomic_list_concat(Parts, '-', Flag),
    format(user_error, "bound reached (~w ~w); raise it with --~w~n", [Name, N, Flag]),
    throw(qgolog_exit(1)).

                 /*******************************
                 *            ONLINE            *
                 *******************************/

online_run(Domain, Call, Options, How) :-
    (   option(vanilla(true), Options)
    ->  Sem = vanilla
    ;   Sem = main
    ),
    (   option(sensing(SFile), Options)
    ->  term_lines(SFile, sensing, Outcomes)
    ;   Outcomes = []
    ),
    (   option(exog(EFile), Options)
    ->  term_lines(EFile, exog, Script),
        exog_script_valid(Domain, Script)
    ;   Script = []
    ),
    option(max_nodes(MaxNodes), Options, 1000000),
    option(max_steps(MaxSteps), Options, 100000),
    RunOptions = [ semantics(Sem), sensing(Outcomes), exog(Script),
                   max_nodes(MaxNodes), max_steps(MaxSteps) ],
    (   option(device(Command), Options)
    ->  option(device_timeout(Timeout), Options, 5),
        setup_call_cleanup(
            device_open(Command, [timeout(Timeout)], Device),
            program_run(Domain, Call, [device(Device)|RunOptions], Run),
            device_close(Device))
    ;   program_run(Domain, Call, RunOptions, Run)
    ),
    Run = run(Events, Ending, Sit),
    run_actions(Run, Actions),
    situation_state(Sit, State),
    report(How, Actions, Events, Ending, State).

%   report(+how(Format, Trace, Domain), +Actions, +Events, +Ending, +State)
report(how(text, Trace, Domain), Actions, Events, Ending, _) :-
    forall(member(A, Actions), ( write(A), nl )),
    (   Trace == true
    ->  trace_steps(Domain, Events, Steps),
        nl,
        trace_text(Domain, Steps, current_output)
    ;   true
    ),
    flush_output,
    ending_status(Ending).
report(how(json, Trace, Domain), Actions, Events, Ending, State) :-
    (   Trace == true
    ->  trace_steps(Domain, Events, Steps),
        trace_json(Domain, Steps, TraceJ),
        Extra = _{trace:TraceJ}
    ;   Extra = _{}
    ),
    json_report(Actions, Events, Ending, State, Extra),
    ending_status(Ending).

ending_status(final) :- !.
ending_status(stuck) :- !,
    format(user_error, "no execution~n", []),
    throw(qgolog_exit(1)).
ending_status(aborted) :- !,
    format(user_error, "aborted~n", []),
    throw(qgolog_exit(1)).
ending_status(bound(max_steps(N))) :- !,
    format(user_error, "bound reached (max_steps ~w): stopped after ~D actions; raise it with --max-steps~n", [N, N]),
    throw(qgolog_exit(1)).
ending_status(error(E)) :-
    (   E = error(qgolog(search_bound(_, _)), _)
    ->  print_message(error, E),
        throw(qgolog_exit(1))
    ;   throw(E)
    ).

json_report(Actions, Events, Ending, State) :-
    json_report(Actions, Events, Ending, State, _{}).

json_report(Actions, Events, Ending, State, Extra0) :-
    maplist([A, S]>>format(string(S), "~w", [A]), Actions, Strings),
    maplist(json_event, Events, JEvents),
    ending_name(Ending, Name, Extra),
    (   State == none
    ->  Final = null
    ;   state_pairs(State, Pairs),
        maplist(json_pair, Pairs, JPairs),
        dict_pairs(Final, _, JPairs)
    ),
    Dict0 = _{actions:Strings, events:JEvents, final:Final, ended:Name},
    put_dict(Extra, Dict0, Dict1),
    put_dict(Extra0, Dict1, Dict),
    json_write_dict(current_output, Dict, [width(0)]),
    nl.

ending_name(final, final, _{}).
ending_name(stuck, stuck, _{}).
ending_name(aborted, aborted, _{}).
ending_name(bound, bound, _{}).
ending_name(bound(B), bound, _{bound:S}) :-
    format(string(S), "~w", [B]).
ending_name(error(E), error, _{error:S}) :-
    error_sentence(E, S0),
    split_string(S0, "", "\n ", [S]).

error_sentence(E, S) :-
    (   catch(phrase('$messages':translate_message(E), Lines), _, fail)
    ->  true
    ;   Lines = ['~p'-[E]]
    ),
    with_output_to(string(S),
                   print_message_lines(current_output, '', Lines)).

json_event(action(A), _{action:S}) :-
    format(string(S), "~w", [A]).
json_event(action(A, sensed(O)), _{action:S, sensed:OS}) :-
    format(string(S), "~w", [A]),
    format(string(OS), "~w", [O]).
json_event(exog(A), _{exog:S}) :-
    format(string(S), "~w", [A]).
json_event(sys(X), _{action:S, system:true}) :-
    format(string(S), "~w", [X]).

%   procedure_call(+Domain, +Text, -Call): the procedure named by Text,
%   read as data (never called).

procedure_call(Domain, Text, Call) :-
    catch(term_string(Call, Text), _, fail),
    callable(Call),
    domain_procedure(Domain, Call, _),
    !.
procedure_call(_, Text, _) :-
    throw(error(qgolog(no_procedure(Text)), _)).

%!  term_lines(+File, +What, -Terms) is det.
%
%   Terms are the terms of File, one per non-blank line (lines starting
%   with % are comments), each with or without a trailing full stop,
%   read as data (never called).  What (sensing, exog) names the file in
%   errors.
%
%   @error qgolog(no_input_file(What, File)) or
%   qgolog(bad_input_line(What, File, Line, Text)).

term_lines(File, What, Terms) :-
    (   exists_file(File)
    ->  true
    ;   throw(error(qgolog(no_input_file(What, File)), _))
    ),
    read_file_to_string(File, String, []),
    split_string(String, "\n", "", Lines),
    foldl(line_term(What, File), Lines, Items, 1, _),
    append(Items, Terms).

line_term(What, File, Line0, Items, N0, N) :-
    N is N0 + 1,
    normalize_space(string(Line1), Line0),
    (   ( Line1 == "" ; sub_string(Line1, 0, 1, _, "%") )
    ->  Items = []
    ;   (   sub_string(Line1, B, 1, 0, "."),
            sub_string(Line1, 0, B, _, Text0),
            \+ sub_string(Text0, _, 1, 0, ".")
        ->  Text = Text0
        ;   Text = Line1
        ),
        (   catch(term_string(T, Text), error(syntax_error(_), _), fail)
        ->  Items = [T]
        ;   throw(error(qgolog(bad_input_line(What, File, N0, Line1)), _))
        )
    ).

json_pair(F-V, Key-J) :-
    format(atom(Key), "~q", [F]),
    fluent_value_json(V, J).

prolog:message(error(qgolog(no_procedure(Text)), _)) -->
    [ 'The domain has no procedure ~w.'-[Text] ].
prolog:message(error(qgolog(no_input_file(What, File)), _)) -->
    [ 'There is no ~w file ~w.'-[What, File] ].
prolog:message(error(qgolog(bad_input_line(What, File, Line, Text)), _)) -->
    [ '~w:~w: "~w" is not a term (the ~w file has one term per line).'-[File, Line, Text, What] ].
