:- module(qgolog_cli_solve,
          [ cmd_solve/1,                % +Argv
            scale_option/2              % +Options, -Scale
          ]).

/** <module> qgolog solve: plan one scenario and run it in the world

    qgolog solve --initial 7,2,0,11,6 --goal S,S,M,M,S
    qgolog solve --initial 7,2,0,11,6 --goal-counts 4,3,8,8,3
    qgolog solve --scenario scenarios/table3.json --planner optimal --format json --trace
    qgolog solve --initial 3,9,0,6 --goal M,S,S,M --scale scales/width3.json
*/

:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/scenario)).
:- use_module(library(qgolog/blocks/solve)).
:- use_module(library(qgolog/blocks/tables)).
:- use_module(library(qgolog/cli/render)).
:- use_module(library(qgolog/cli/qgolog)).
:- use_module(library(qgolog/cli/scenario_flags)).
:- use_module(library(qgolog/cli/time_limit)).

opt_type(initial,     initial,     atom).
opt_type(goal,        goal,        atom).
opt_type(goal_counts, goal_counts, atom).
opt_type(scenario,    scenario,    file(read)).
opt_type(planner,     planner,     oneof([search, engine, optimal, robust])).
opt_type(model,       model,       oneof([paper, interval, probability])).
opt_type(scale,       scale,       file(read)).
opt_type(format,      format,      oneof([text, json])).
opt_type(trace,       trace,       boolean).
opt_type(max_nodes, max_nodes, nonneg).
opt_type(closest_nodes, closest_nodes, nonneg).
opt_type(time_limit,  time_limit,  number).

opt_help(help(usage), " solve [--initial C1,C2,..] [--goal Q1,Q2,..|--goal-counts C1,..] [--scenario FILE] [options]").
opt_help(initial,     "True initial counts, e.g. 7,2,0,11,6").
opt_help(goal,        "Goal qualities (full names or first letters), e.g. S,S,M,M,S").
opt_help(goal_counts, "A goal configuration of counts the robot observes").
opt_help(scenario,    "A scenario JSON file (flags given as well override it)").
opt_help(planner,     "search (the paper's lexical-first shortest plan, default), engine (the same plan by the engine's generic search, slow), optimal or robust").
opt_help(model,       "Belief model: paper (default), interval or probability").
opt_help(scale,       "A scale JSON file (default: the paper's zero/small/medium/large)").
opt_help(format,      "Output format: text (default) or json").
opt_help(trace,       "Also show the belief degrees after every action").
opt_help(max_nodes,   "Engine planner: nodes for the goal search (default 20000)").
opt_help(closest_nodes, "Engine planner: nodes for the closest situation when the goal is unreachable (default 5000)").
opt_help(time_limit,  "Stop with an error when planning and running take longer than this many seconds (default: no limit)").

%!  cmd_solve(+Argv:list(atom)) is det.

cmd_solve(Argv) :-
    argv_options(Argv, Positional, Options, []),
    (   Positional == []
    ->  true
    ;   cli_fail(format("solve takes no positional arguments (got ~w).", [Positional]))
    ),
    time_limit_option(Options, Limit),
    request_from_options(Options, Request),
    call_within_limit(solve, Limit, solve(Request, Result)),
    option(format(Format), Options, text),
    print_result(Format, Result).

request_from_options(Options, Request) :-
    (   option(scenario(File), Options)
    ->  scenario_file_dict(File, Base)
    ;   Base = _{}
    ),
    (   option(scale(ScaleFile), Options)
    ->  scale_from_file(ScaleFile, Scale),
        R0 = Base.put(scale, Scale)
    ;   R0 = Base
    ),
    scenario_flags(Options, [initial, goal, goal_counts, planner, model, trace,
                             max_nodes, closest_nodes],
                   R0, R),
    (   get_dict(initial, R, _)
    ->  true
    ;   option(scenario(File), Options)
    ->  missing_initial(File, R)
    ;   cli_fail("Give the initial counts with --initial C1,C2,... or a --scenario file.")
    ),
    scenario_from_json(R, Request).

%   A scenario file without "initial": say what is wrong with that file
%   (an unknown key, when it is no scenario at all, e.g. a scale file).
missing_initial(File, R) :-
    catch(scenario_from_json(R, _),
          error(qgolog(bad_scenario(_, Why)), _),
          throw(error(qgolog(bad_scenario(File, Why)), _))),
    cli_fail(format("Scenario ~w has no \"initial\" counts; give them there or with --initial C1,C2,....", [File])).

%!  scale_option(+Options, -Scale) is det.
%
%   The scale of a --scale FILE flag, else the paper's.

scale_option(Options, Scale) :-
    (   option(scale(File), Options)
    ->  scale_from_file(File, Scale)
    ;   paper_scale(Scale)
    ).

print_result(json, Result) :-
    json_write_dict(current_output, Result, [width(0)]),
    nl.
print_result(text, Result) :-
    format(atom(Caption), 'Scenario solved by the ~w planner, run in the world.',
           [Result.planner]),
    result_table(Caption, Result, Table),
    render_table(text, none, Table, current_output),
    plan_text(Result.plan, PlanText0),
    (   PlanText0 == ''
    ->  PlanText = '(no moves)'
    ;   PlanText = PlanText0
    ),
    format("Plan (~w planner, ~w model): ~w~n", [Result.planner, Result.model, PlanText]),
    format("Moves: ~w, failed in the world: ~w.~n", [Result.moves, Result.failed]),
    print_outcome(Result),
    (   get_dict(trace, Result, Trace)
    ->  print_trace(Trace)
    ;   true
    ).

%   What the model believes at the end: for the paper model whether the
%   believed goal is reached (or the closest situation), for the exact
%   models the chance of success, as a decimal with the exact fraction.
print_outcome(Result) :-
    Result.model \== paper,
    !,
    probability_text(Result.p_success, Result.p_success_exact, PText),
    maplist(cell_text, Result.p_column, Cols),
    atomic_list_concat(Cols, ', ', ColText),
    (   Result.reached == true
    ->  format("Under the ~w model the goal is certainly reached: probability of success ~w.~n",
               [Result.model, PText])
    ;   format("Under the ~w model the goal is not certain: probability of success ~w; per column: ~w.~n",
               [Result.model, PText, ColText])
    ).
print_outcome(Result) :-
    (   get_dict(p_success, Result, P)
    ->  probability_text(P, Result.p_success_exact, PText),
        format("Probability of success (uniform prior over the observed intervals): ~w.~n", [PText])
    ;   true
    ),
    (   Result.reached == true
    ->  format("The believed goal is reached.~n")
    ;   Result.planner == robust
    ->  format("The paper model does not believe the goal reached after this plan (the robust planner maximises the probability of success instead).~n")
    ;   Result.get(exhaustive) == false
    ->  format("No plan reaching the believed goal was found within the search bound; this is the closest situation among the ~w explored (raise --closest-nodes to search further).~n",
               [Result.nodes])
    ;   format("The believed goal cannot be reached; this is the closest situation.~n")
    ).

%   0.25 (exactly 1/4); an exact decimal needs no fraction beside it.
probability_text(P, Exact, Text) :-
    cell_text(P, Dec),
    (   ( Exact == Dec ; \+ sub_atom(Exact, _, _, _, '/') )
    ->  Text = Dec
    ;   format(atom(Text), '~w (exactly ~w)', [Dec, Exact])
    ).

print_trace(Trace) :-
    format("~nTrace (degrees of the qualities with a positive degree, per column):~n", []),
    forall(member(Step, Trace), print_step(Step)).

print_step(Step) :-
    step_action_text(Step, Action),
    maplist(degrees_text, Step.degrees, Texts),
    atomic_list_concat(Texts, ' | ', Line),
    format("~w~t~5|~w~t~25|~w~n", [Step.step, Action, Line]).

step_action_text(Step, start) :-
    Step.action == null,
    !.
step_action_text(Step, Text) :-
    Step.action = [F, T],
    (   Step.failed == true
    ->  Suffix = ' FAILED'
    ;   Suffix = ''
    ),
    format(atom(Text), 'move(~w,~w)~w', [F, T, Suffix]).

degrees_text(Dict, Text) :-
    dict_pairs(Dict, _, Pairs),
    include([_-D]>>(D > 0), Pairs, Positive),
    maplist([Q-D, A]>>(cell_text(D, DT), sub_atom(Q, 0, 1, _, L), upcase_atom(L, U),
                       format(atom(A), '~w ~w', [U, DT])), Positive, As),
    atomic_list_concat(As, ' ', Text).
