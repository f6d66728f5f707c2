:- module(qgolog_blocks_solve,
          [ solve/2,                    % +Request, -Result
            plan_beliefs/7,             % +Model, +Scale, +Observed, +Priors, +Plan, -Beliefs, -Steps
            belief_row/4                % +Model, +Scale, +Beliefs, -DegreeDicts
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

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
:- use_module(library(assoc)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/model)).
:- use_module(library(qgolog/blocks/world)).
:- use_module(library(qgolog/blocks/scenario)).
:- use_module(library(qgolog/blocks/planners)).

%!  solve(+Request:dict, -Result:dict) is det.
%
%   Solve the scenario of Request (see qgolog_blocks_scenario:check_request/2).
%
%   @error qgolog(bad_scenario(_,_)) for bad input; the planners' errors.

solve(Request0, Result) :-
    check_request(Request0, Request),
    _{scale:Scale, initial:Initial, goal:Goal, planner:Planner,
      model:Model, trace:Trace} :< Request,
    observe_counts(Scale, Initial, Observed),
    plan_scenario(Request, Observed, Planned),
    Plan = Planned.plan,
    request_priors(Request, Observed, Priors),
    (   Trace == true
    ->  plan_beliefs(Model, Scale, Observed, Priors, Plan, Final, Steps)
    ;   plan_final_beliefs(Model, Scale, Observed, Priors, Plan, Final)
    ),
    maplist(model_main(Model, Scale), Final, Believed),
    execute_plan(Initial, Plan, Counts, Failed),
    columns_achieved(Scale, Counts, Goal, Achieved),
    maplist(move_pair, Plan, Pairs),
    length(Plan, Moves),
    model_goal_belief(Model, Scale, Final, Goal, Reached, Belief),
    Result0 = _{initial:Initial, observed:Observed, goal:Goal,
                scale:Scale.name, model:Model, planner:Planner,
                plan:Pairs, moves:Moves, reached:Reached,
                believed:Believed, final:Counts, failed:Failed,
                achieved:Achieved},
    del_dict(plan, Planned, _, Extra0),
    del_dict(reached, Extra0, _, Extra),
    fraction_key(Extra, Extra1),
    Result1 = Result0.put(Extra1).put(Belief),
    (   Trace == true
    ->  trace_steps(Model, Scale, Initial, Plan, Steps, TraceList),
        Result = Result1.put(trace, TraceList)
    ;   Result = Result1
    ).

move_pair(move(From, To), [From, To]).

%   What the chosen model believes of the goal after the plan.  The
%   paper model: every goal quality has degree > 1/2 (the paper's goal
%   test).  The exact models: the degree of a goal quality is the
%   chance that the column lies in it, so the goal is reached when every
%   column is certainly in its goal; the chances are reported as
%   p_column, their product as p_success (columns are independent), and
%   p_success_exact as a fraction "N/D".
model_goal_belief(Model, Scale, Final, Goal, Reached, Belief) :-
    maplist(goal_degree(Model, Scale), Final, Goal, Degrees),
    (   Model == paper
    ->  (   forall(member(D, Degrees), D > 1r2)
        ->  Reached = true
        ;   Reached = false
        ),
        Belief = _{}
    ;   foldl([D, P0, P]>>(P is P0 * D), Degrees, 1, PSuccess),
        (   PSuccess =:= 1
        ->  Reached = true
        ;   Reached = false
        ),
        maplist([D, F]>>(F is float(D)), Degrees, PColumn),
        PFloat is float(PSuccess),
        fraction_text(PSuccess, Exact),
        Belief = _{p_success:PFloat, p_column:PColumn,
                   p_success_exact:Exact, guaranteed:Reached}
    ).

goal_degree(Model, Scale, Belief, Quality, Degree) :-
    model_degrees(Model, Scale, Belief, Pairs),
    memberchk(Quality-Degree, Pairs).

%   A planner's exact probability (robust: "1r4", SWI-Prolog's rational
%   syntax) as the fraction "1/4".
fraction_key(Extra0, Extra) :-
    (   get_dict(p_success_exact, Extra0, E0),
        atom(E0),
        atomic_list_concat([N, D], r, E0)
    ->  atomic_list_concat([N, D], /, E),
        put_dict(p_success_exact, Extra0, E, Extra)
    ;   Extra = Extra0
    ).

fraction_text(P, Text) :-
    R is rationalize(P),
    N is numerator(R),
    D is denominator(R),
    (   D =:= 1
    ->  format(atom(Text), '~w', [N])
    ;   format(atom(Text), '~w/~w', [N, D])
    ).

%   One prior per column: `uniform`, or Count-Weight pairs from the
%   request's "prior" entry (checked by the model).
request_priors(Request, Observed, Priors) :-
    (   get_dict(prior, Request, Priors0)
    ->  Priors = Priors0
    ;   maplist(uniform_prior, Observed, Priors)
    ).

uniform_prior(_, uniform).

%!  plan_beliefs(+Model, +Scale, +Observed, +Priors, +Plan, -Beliefs, -Steps) is det.
%
%   Replay Plan through belief model Model (qgolog_qbelief_model) from the
%   observed qualities (and priors: `uniform` or Count-Weight pairs, one
%   per column).  Beliefs are the final beliefs, Steps the list of
%   belief vectors after each step, the start first.
%
%   @error domain_error(possible_move, Move) if the paper model's
%   precondition fails for a move.

plan_beliefs(Model, Scale, Observed, Priors, Plan, Beliefs, [B0|Steps]) :-
    maplist(initial_belief(Model, Scale), Observed, Priors, B0),
    foldl(belief_step(Model, Scale), Plan, Steps, B0, Beliefs).

initial_belief(Model, Scale, Quality, Prior, Belief) :-
    (   Prior == uniform
    ->  Options = []
    ;   Options = [prior(Prior)]
    ),
    model_initial(Model, Scale, Quality, Options, Belief).

belief_step(Model, Scale, Move, Bs, Bs0, Bs) :-
    Move = move(From, To),
    nth1(From, Bs0, BF0),
    (   model_take_possible(Model, Scale, BF0)
    ->  true
    ;   domain_error(possible_move, Move)
    ),
    model_take(Model, Scale, BF0, BF),
    replace_nth1(From, Bs0, BF, Bs1),
    nth1(To, Bs1, BT0),
    model_put(Model, Scale, BT0, BT),
    replace_nth1(To, Bs1, BT, Bs).

%   The final beliefs only, in O(moves * log columns): the beliefs are
%   kept in an assoc by column, so that plans of many columns replay
%   in time (plan_beliefs/7 keeps every step, for the trace).
plan_final_beliefs(Model, Scale, Observed, Priors, Plan, Beliefs) :-
    maplist(initial_belief(Model, Scale), Observed, Priors, B0),
    length(B0, N),
    numlist_(N, Is),
    pairs_keys_values(Pairs, Is, B0),
    list_to_assoc(Pairs, A0),
    foldl(assoc_belief_step(Model, Scale), Plan, A0, A),
    assoc_to_values(A, Beliefs).

numlist_(0, []) :-
    !.
numlist_(N, Is) :-
    numlist(1, N, Is).

assoc_belief_step(Model, Scale, Move, A0, A) :-
    Move = move(From, To),
    get_assoc(From, A0, BF0),
    (   model_take_possible(Model, Scale, BF0)
    ->  true
    ;   domain_error(possible_move, Move)
    ),
    model_take(Model, Scale, BF0, BF),
    put_assoc(From, A0, BF, A1),
    get_assoc(To, A1, BT0),
    model_put(Model, Scale, BT0, BT),
    put_assoc(To, A1, BT, A).

replace_nth1(I, List0, X, List) :-
    nth1(I, List0, _, Rest),
    nth1(I, List, X, Rest).

%!  belief_row(+Model, +Scale, +Beliefs, -DegreeDicts) is det.
%
%   One dict `quality: degree` (floats) per column.

belief_row(Model, Scale, Beliefs, Dicts) :-
    maplist(belief_dict(Model, Scale), Beliefs, Dicts).

belief_dict(Model, Scale, B, Dict) :-
    model_degrees(Model, Scale, B, Pairs0),
    maplist(float_degree, Pairs0, Pairs),
    dict_pairs(Dict, _, Pairs).

float_degree(Q-D, Q-F) :-
    F is float(D).

trace_steps(Model, Scale, Initial, Plan, Steps, Trace) :-
    Steps = [B0|Rest],
    step_dict(Model, Scale, 0, null, B0, Initial, false, T0),
    trace_rest(Plan, Rest, Model, Scale, 1, Initial, Ts),
    Trace = [T0|Ts].

trace_rest([], [], _, _, _, _, []).
trace_rest([Move|Moves], [Bs|Bss], Model, Scale, K, Counts0, [T|Ts]) :-
    execute_move(Move, Counts0, Counts, Ok),
    (   Ok == true -> Failed = false ; Failed = true ),
    move_pair(Move, Pair),
    step_dict(Model, Scale, K, Pair, Bs, Counts, Failed, T),
    K1 is K + 1,
    trace_rest(Moves, Bss, Model, Scale, K1, Counts, Ts).

step_dict(Model, Scale, K, Action, Bs, Counts, Failed, Dict) :-
    maplist(model_main(Model, Scale), Bs, Believed),
    belief_row(Model, Scale, Bs, Degrees),
    Dict = _{step:K, action:Action, believed:Believed, degrees:Degrees,
             counts:Counts, failed:Failed}.
