:- module(blocks_solve,
          [ solve/2,                    % +Request, -Result
            plan_beliefs/5,             % +Scale, +Observed, +Plan, -Beliefs, -Steps
            belief_row/3                % +Scale, +Beliefs, -DegreeDicts
          ]).

/** <module> One moving-blocks scenario, end to end

solve/2 is the pipeline behind `qgolog solve` and the web explorer's
`/api/solve`: observe the true counts as qualities, plan on beliefs with the
chosen planner, replay the plan through the belief model (the beliefs the
robot ends with, and the trace), and run the plan open loop in the
simulated world (final true counts, failed moves, achievement).

The result is a dict with plain JSON values (atoms, numbers, booleans,
lists), as documented in docs/INTERFACES.md.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qbelief/scale)).
:- use_module(library(qbelief/paper)).
:- use_module(library(blocks/world)).
:- use_module(library(blocks/scenario)).
:- use_module(library(blocks/planners)).

%!  solve(+Request:dict, -Result:dict) is det.
%
%   Solve the scenario of Request (see blocks_scenario:check_request/2).
%
%   @error qgolog(bad_scenario(_,_)) for bad input; the planners' errors.

solve(Request0, Result) :-
    check_request(Request0, Request),
    _{scale:Scale, initial:Initial, goal:Goal, planner:Planner,
      model:Model, trace:Trace} :< Request,
    observe_counts(Scale, Initial, Observed),
    plan_scenario(Request, Observed, Planned),
    Plan = Planned.plan,
    plan_beliefs(Scale, Observed, Plan, Final, Steps),
    maplist(belief_main, Final, Believed),
    execute_plan(Initial, Plan, Counts, Failed),
    columns_achieved(Scale, Counts, Goal, Achieved),
    maplist(move_pair, Plan, Pairs),
    length(Plan, Moves),
    Result0 = _{initial:Initial, observed:Observed, goal:Goal,
                scale:Scale.name, model:Model, planner:Planner,
                plan:Pairs, moves:Moves, reached:Planned.reached,
                believed:Believed, final:Counts, failed:Failed,
                achieved:Achieved},
    dict_pairs(Planned, _, Extra0),
    exclude([K-_]>>memberchk(K, [plan, reached]), Extra0, Extra),
    dict_pairs(ExtraDict, _, Extra),
    Result1 = Result0.put(ExtraDict),
    (   Trace == true
    ->  trace_steps(Scale, Initial, Plan, Steps, TraceList),
        Result = Result1.put(trace, TraceList)
    ;   Result = Result1
    ).

move_pair(move(From, To), [From, To]).

%!  plan_beliefs(+Scale, +Observed, +Plan, -Beliefs, -Steps) is det.
%
%   Replay Plan through the paper's model from the observed qualities.
%   Beliefs are the final beliefs (pb/2 terms), Steps the list of belief
%   vectors after each step, the start first.
%
%   @error domain_error(possible_move, Move) if a move is not possible.

plan_beliefs(Scale, Observed, Plan, Beliefs, [B0|Steps]) :-
    maplist(observed_belief(Scale), Observed, B0),
    foldl(belief_step(Scale), Plan, Steps, B0, Beliefs).

belief_step(Scale, Move, Bs, Bs0, Bs) :-
    Move = move(From, To),
    nth1(From, Bs0, BF0),
    (   take_possible(Scale, BF0)
    ->  true
    ;   domain_error(possible_move, Move)
    ),
    belief_after_take(Scale, BF0, BF),
    replace_nth1(From, Bs0, BF, Bs1),
    nth1(To, Bs1, BT0),
    belief_after_put(Scale, BT0, BT),
    replace_nth1(To, Bs1, BT, Bs).

replace_nth1(I, List0, X, List) :-
    nth1(I, List0, _, Rest),
    nth1(I, List, X, Rest).

%!  belief_row(+Scale, +Beliefs, -DegreeDicts) is det.
%
%   One dict `quality: degree` (floats) per column.

belief_row(Scale, Beliefs, Dicts) :-
    maplist(belief_dict(Scale), Beliefs, Dicts).

belief_dict(Scale, B, Dict) :-
    belief_degrees(Scale, B, Pairs0),
    maplist([Q-D, Q-F]>>(F is float(D)), Pairs0, Pairs),
    dict_pairs(Dict, _, Pairs).

trace_steps(Scale, Initial, Plan, Steps, Trace) :-
    Steps = [B0|Rest],
    step_dict(Scale, 0, null, B0, Initial, false, T0),
    trace_rest(Plan, Rest, Scale, 1, Initial, Ts),
    Trace = [T0|Ts].

trace_rest([], [], _, _, _, []).
trace_rest([Move|Moves], [Bs|Bss], Scale, K, Counts0, [T|Ts]) :-
    execute_move(Move, Counts0, Counts, Ok),
    (   Ok == true -> Failed = false ; Failed = true ),
    move_pair(Move, Pair),
    step_dict(Scale, K, Pair, Bs, Counts, Failed, T),
    K1 is K + 1,
    trace_rest(Moves, Bss, Scale, K1, Counts, Ts).

step_dict(Scale, K, Action, Bs, Counts, Failed, Dict) :-
    maplist(belief_main, Bs, Believed),
    belief_row(Scale, Bs, Degrees),
    Dict = _{step:K, action:Action, believed:Believed, degrees:Degrees,
             counts:Counts, failed:Failed}.
