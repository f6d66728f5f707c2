:- module(qgolog_blocks_planners,
          [ plan_scenario/3,            % +Request, +Observed, -Planned
            planner_name/1              % ?Name
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The moving-blocks planners behind one predicate

plan_scenario/3 runs the planner a request names and returns a dict with at
least `plan` (a list of move(From,To)) and `reached` (true when the believed
goal holds at the end, false for the closest situation); planners may add
keys of their own (figures such as `nodes` or `p_success`), which solve/2
passes on to its result.

`search` (the default) is the paper's planner: the shortest plan that
comes first in lexical order of moves, or the lexical-first shortest
plan to the closest situation, exact (qgolog_blocks_lexical); it adds
`nodes`, the situations its lexical search expanded.  `engine` is the
same planner run as the engine's generic breadth-first search over the
generated action theory (qgolog_blocks_search_planner): the same plans,
much slower, bounded by `max_nodes` and `closest_nodes`; it adds `nodes`,
and `exhaustive: false` when its node bound cut the search for the
closest situation short.  `optimal` (qgolog_blocks_optimal) answers
with a shortest plan in any order; where it refuses the scenario's size
(more than 8 columns and none of its own methods proves a plan), the
lexical planner's plan, also a shortest plan to the closest situation,
stands in for it up to 12 columns, with `proved_by: search`.  For the robust
planner `reached` is true when
the plan succeeds with a positive probability; `p_success` (a float),
`p_success_exact` (e.g. `1r4`), `p_column`, `changes` and `guaranteed`
(success is certain) say more.

Each planner lives in its own module, loaded the first time it is used.
*/

:- use_module(library(error)).

%!  planner_name(?Name) is nondet.
%
%   The planners a request may name.

planner_name(search).
planner_name(engine).
planner_name(optimal).
planner_name(robust).

planner_library(search,  library(qgolog/blocks/lexical)).
planner_library(engine,  library(qgolog/blocks/search_planner)).
planner_library(optimal, library(qgolog/blocks/optimal)).
planner_library(robust,  library(qgolog/blocks/robust)).

%!  plan_scenario(+Request:dict, +Observed:list, -Planned:dict) is det.
%
%   Plan for a checked request (qgolog_blocks_scenario:check_request/2).

plan_scenario(Request, Observed, Planned) :-
    Planner = Request.planner,
    must_be(oneof([search, engine, optimal, robust]), Planner),
    planner_library(Planner, Library),
    use_module(Library),
    planner_run(Planner, Request, Observed, Planned).

planner_run(search, Request, Observed, Planned) :-
    qgolog_blocks_lexical:lexical_plan(Request.scale, Observed, Request.goal,
                                      Plan, Reached, Stats),
    Planned = _{plan:Plan, reached:Reached, nodes:Stats.nodes}.
planner_run(engine, Request, Observed, Planned) :-
    findall(Opt, search_option(Request, Opt), Options),
    qgolog_blocks_search_planner:search_plan(Request.scale, Observed, Request.goal,
                                      Options, Plan, Reached, Stats),
    Planned0 = _{plan:Plan, reached:Reached, nodes:Stats.nodes},
    (   get_dict(bound, Stats, _)
    ->  Planned = Planned0.put(exhaustive, false)
    ;   Planned = Planned0
    ).
planner_run(optimal, Request, Observed, Planned) :-
    catch(( qgolog_blocks_optimal:optimal_plan(Request.scale, Observed,
                                               Request.goal, Plan, Reached),
            Planned = _{plan:Plan, reached:Reached} ),
          error(qgolog(optimal_limit(Stage, N, Max)), Context),
          optimal_by_search(Request, Observed,
                            error(qgolog(optimal_limit(Stage, N, Max)), Context),
                            Planned)).
planner_run(robust, Request, Observed, Planned) :-
    (   get_dict(prior, Request, Priors)
    ->  Options = [priors(Priors)]
    ;   Options = []
    ),
    qgolog_blocks_robust:robust_plan(Request.scale, Observed, Request.goal, Options, R),
    P = R.p_success,
    (   P > 0 -> Reached = true ; Reached = false ),
    maplist(float_probability, R.p_column, PColumn),
    format(atom(Exact), '~w', [P]),
    Planned = _{plan:R.plan, reached:Reached, p_success:PF,
                p_success_exact:Exact, p_column:PColumn,
                changes:R.changes, guaranteed:R.guaranteed},
    PF is float(P).

%   optimal_by_search(+Request, +Observed, +Refusal, -Planned): where the
%   optimal planner refuses the scenario's size, the lexical planner's
%   plan, itself a shortest plan to the closest situation (its budgets
%   grow from a lower bound), with `proved_by: search`; the refusal
%   stands when the lexical planner does not take the scenario on (more
%   than 12 columns, or a scale too large for it).
optimal_by_search(Request, Observed, Refusal, Planned) :-
    use_module(library(qgolog/blocks/lexical)),
    catch(qgolog_blocks_lexical:lexical_plan(Request.scale, Observed,
                                             Request.goal, Plan, Reached, _),
          error(qgolog(Why), Context),
          (   (   Why = lexical_too_many_columns(_, _)
              ;   Why = lexical_scale_too_large(_, _)
              )
          ->  throw(Refusal)
          ;   throw(error(qgolog(Why), Context))
          )),
    Planned = _{plan:Plan, reached:Reached, proved_by:search}.

search_option(Request, max_nodes(N)) :-
    get_dict(max_nodes, Request, N).
search_option(Request, closest_nodes(N)) :-
    get_dict(closest_nodes, Request, N).

float_probability(P, F) :-
    F is float(P).
