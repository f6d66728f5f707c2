:- module(blocks_planners,
          [ plan_scenario/3,            % +Request, +Observed, -Planned
            planner_name/1              % ?Name
          ]).

/** <module> The moving-blocks planners behind one predicate

plan_scenario/3 runs the planner a request names and returns a dict with at
least `plan` (a list of move(From,To)) and `reached` (true when the believed
goal holds at the end, false for the closest situation); planners may add
keys of their own (figures such as `nodes` or `p_success`), which solve/2
passes on to its result.

Each planner lives in its own module, loaded the first time it is used.
*/

:- use_module(library(error)).

%!  planner_name(?Name) is nondet.
%
%   The planners a request may name.

planner_name(search).
planner_name(optimal).
planner_name(robust).

planner_library(search,  library(blocks/search_planner)).
planner_library(optimal, library(blocks/optimal)).
planner_library(robust,  library(blocks/robust)).

%!  plan_scenario(+Request:dict, +Observed:list, -Planned:dict) is det.
%
%   Plan for a checked request (blocks_scenario:check_request/2).

plan_scenario(Request, Observed, Planned) :-
    Planner = Request.planner,
    must_be(oneof([search, optimal, robust]), Planner),
    planner_library(Planner, Library),
    use_module(Library),
    planner_run(Planner, Request, Observed, Planned).

planner_run(search, Request, Observed, _{plan:Plan, reached:Reached, nodes:Nodes}) :-
    blocks_search_planner:search_plan(Request.scale, Observed, Request.goal,
                                      [], Plan, Reached, Stats),
    Nodes = Stats.nodes.
planner_run(optimal, Request, Observed, _{plan:Plan, reached:Reached}) :-
    blocks_optimal:optimal_plan(Request.scale, Observed, Request.goal,
                                Plan, Reached).
planner_run(robust, Request, Observed, Planned) :-
    blocks_robust:robust_solve(Request, Observed, Planned).
