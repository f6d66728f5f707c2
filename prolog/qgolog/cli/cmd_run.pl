:- module(qgolog_cli_run,
          [ cmd_run/1                   % +Argv
          ]).

/** <module> qgolog run: execute a procedure of a domain file offline

    qgolog run domains/counter.pl
    qgolog run domains/counter.pl --proc main --format json
    qgolog run domains/counter.pl --proc 'reach(7)' --max-depth 10

Loads the domain file, searches (breadth-first, qgolog_golog_search) for an
execution of the procedure from the initial situation and prints its
actions one per line, or as JSON `{"actions": [...], "final": {...}}`.
No execution: `no execution` on stderr, exit 1.  A bound reached:
`bound reached (max_nodes N)` on stderr, exit 1.  A bad domain file or
flag: one sentence on stderr, exit 2.
*/

:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/search)).
:- use_module(library(qgolog/cli/qgolog)).

:- multifile prolog:message//1.

opt_type(proc,        proc,      atom).
opt_type(format,      format,    oneof([text, json])).
opt_type(max_depth,   max_depth, nonneg).
opt_type(max_nodes,   max_nodes, between(1, inf)).

opt_help(help(usage), " run DOMAIN_FILE [--proc NAME] [--format text|json] [--max-depth N] [--max-nodes N]").
opt_help(proc,        "The procedure to run (default main); may have arguments, e.g. 'reach(7)'").
opt_help(format,      "Output format: text (one action per line, default) or json").
opt_help(max_depth,   "Longest execution to look for, in actions (default: none)").
opt_help(max_nodes,   "Most configurations to expand (default 1000000)").

%!  cmd_run(+Argv:list(atom)) is det.
%
%   Run the `run` subcommand.
%
%   @throws qgolog_exit(1) when there is no execution or a bound is
%   reached; error terms for bad flags or domain files.

cmd_run(Argv) :-
    argv_options(Argv, Positional, Options, []),
    (   Positional = [File]
    ->  true
    ;   Positional == []
    ->  cli_fail("run needs a domain file: qgolog run DOMAIN_FILE [--proc NAME].")
    ;   format(string(Msg), "run takes one domain file (got ~w).", [Positional]),
        cli_fail(Msg)
    ),
    option(proc(ProcText), Options, main),
    option(format(Format), Options, text),
    domain_load(File, Domain),
    procedure_call(Domain, ProcText, Call),
    search_options(Options, SearchOptions),
    search_program(Domain, Call, SearchOptions, Result),
    report(Result, Format).

search_options(Options, [max_nodes(MaxNodes)|Depth]) :-
    option(max_nodes(MaxNodes), Options, 1000000),
    (   option(max_depth(D), Options)
    ->  Depth = [max_depth(D)]
    ;   Depth = []
    ).

%   procedure_call(+Domain, +Text, -Call): the procedure named by Text,
%   read as data (never called).

procedure_call(Domain, Text, Call) :-
    catch(term_string(Call, Text), _, fail),
    callable(Call),
    domain_procedure(Domain, Call, _),
    !.
procedure_call(_, Text, _) :-
    throw(error(qgolog(no_procedure(Text)), _)).

report(found(Actions, _, _), text) :-
    forall(member(A, Actions), format("~q~n", [A])).
report(found(Actions, State, _), json) :-
    maplist([A, S]>>format(string(S), "~q", [A]), Actions, Strings),
    state_pairs(State, Pairs),
    maplist(json_pair, Pairs, JPairs),
    dict_pairs(Final, _, JPairs),
    json_write_dict(current_output, _{actions:Strings, final:Final},
                    [width(0)]),
    nl.
report(no_execution(_), _) :-
    format(user_error, "no execution~n", []),
    throw(qgolog_exit(1)).
report(bound_reached(Stats), _) :-
    Stats.bound =.. [Name, N],
    format(user_error, "bound reached (~w ~w)~n", [Name, N]),
    throw(qgolog_exit(1)).

json_pair(F-V, Key-J) :-
    format(atom(Key), "~q", [F]),
    json_value(V, J).

json_value(V, J) :-
    (   rational(V), \+ integer(V)
    ->  J is float(V)
    ;   number(V)
    ->  J = V
    ;   atom(V)
    ->  J = V
    ;   format(string(J), "~q", [V])
    ).

prolog:message(error(qgolog(no_procedure(Text)), _)) -->
    [ 'The domain has no procedure ~w.'-[Text] ].
