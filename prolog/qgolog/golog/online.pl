:- module(qgolog_golog_online,
          [ online_run/6,               % :Choose, :Update, :Env, +Start, +Options, -Run
            run_events/2,               % +Run, -Events
            run_stopped/2,              % +Run, -Reason
            run_agent/2,                % +Run, -Agent
            run_environment/2,          % +Run, -Env
            domain_update/5,            % +Domain, +Action, +Outcome, +State0, -State
            program_agent/4,            % +Domain, +Program, +State, -Agent
            program_decision/2,         % +Agent, -Decision
            program_update/4,           % +Action, +Outcome, +Agent0, -Agent
            program_agent_state/2       % +Agent, -State
          ]).

/** <module> The online executor: act, sense, update, choose again

An offline search commits to a whole plan before acting; an online
executor does one action at a time on an *environment*, feeds the result
back into the agent's state, and lets a *policy* choose the next action
from the new state (IndiGolog's online mode).  This module knows nothing
of any domain: everything is passed in as closures of the caller's code
(never data from outside).

    online_run(:Choose, :Update, :Env, +Agent0-Env0, +Options, -Run)

  - `call(Choose, Agent, Decision)`: Decision is `do(Action)`,
    `do(Action, Agent1)` (the policy also revises its own state, e.g. it
    commits to an intention; Agent1 is then updated by the outcome), or
    `stop(Reason)` (the policy's verdict, e.g. `goal`, `unreachable`).
  - `call(Env, Action, Env0, Outcome, Env)`: the environment executes
    Action; Outcome is `ok(Result)` (Result the sensing result, e.g. the
    quality seen, or `true`/`false` for an action that may fail) or
    `fault(Why)` (the environment broke down; the run stops).
  - `call(Update, Action, Outcome, Agent0, Agent)`: the agent's state after
    Action gave Outcome (`ok(Result)` only).

Each closure is called once (its first solution): what is done online
is not undone by backtracking.  The loop stops when the policy says `stop(Reason)`, when the environment
reports `fault(Why)` (reason `fault(Why)`), or when `max_steps(N)`
actions were done (reason `bound`).  The run is the term

    run(Events, Reason, AgentFinal, EnvFinal)

with Events in order, each `event(Step, Action, Outcome, Agent)` (Step
from 1; Agent the state after the update; on a fault the last event has
the agent state before the action).

Options:

  - `max_steps(N)`: at most N actions (default 100);
  - `domain(D)`: a golog domain declaring the actions: every action the
    policy chooses must be a ground action of D (else a type error), and
    an action declared sensing by `senses(Action, Fluent)` is recorded as
    `event(Step, Action, sensed(Fluent, Outcome), Agent)`.

domain_update/5 is the update of an agent whose state is a golog state
of a domain: progression by the action's causal laws, then (IndiGolog's
`senses/2` and `senses/5`) the sensing result is applied.

program_agent/4, program_decision/2 and program_update/4 make a policy of
a Golog program, as IndiGolog's online interpreter does: the agent is
the remaining program and the golog situation; the next action is the
first acting transition of the program after its tests and choices
(qgolog_golog_trans:trans/6, main semantics, alternatives in program
order, no lookahead beyond search blocks, committed once done); the
run stops with `final` when the remaining program may end, and with
`stuck` when it can neither end nor step.  Sensing results enter the
state by domain_update/5, so later tests of the program see them.

    ?- online_run(count_choose, count_update, count_env, 0-none,
                  [max_steps(5)], R).     % see test/test_online.pl
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/program)).
:- use_module(library(qgolog/golog/trans)).

:- meta_predicate
    online_run(2, 4, 4, +, +, -).

:- multifile prolog:message//1.

%!  online_run(:Choose, :Update, :Env, +Start, +Options, -Run) is det.
%
%   Run the act-sense-update loop from Start = `Agent0-Env0` (module
%   documentation).
%
%   @error type_error(online_decision, D) when Choose gives something
%   else than do(Action), do(Action, Agent) or stop(Reason); type_error(online_outcome, O)
%   for a bad environment outcome; qgolog(undeclared_online_action(A, D))
%   when option domain(D) is given and A is none of its actions.

online_run(Choose, Update, Env, Start, Options, Run) :-
    must_be(list, Options),
    (   Start = Agent0-Env0
    ->  true
    ;   type_error(agent_environment_pair, Start)
    ),
    option(max_steps(Max), Options, 100),
    must_be(nonneg, Max),
    (   option(domain(Domain), Options)
    ->  must_be(atom, Domain),
        Check = domain(Domain)
    ;   Check = none
    ),
    loop(1, Max, Check, Choose, Update, Env, Agent0, Env0, Events, Reason,
         Agent, EnvF),
    Run = run(Events, Reason, Agent, EnvF).

loop(Step, Max, Check, Choose, Update, Env, Agent0, Env0, Events, Reason,
     Agent, EnvF) :-
    once(call(Choose, Agent0, Decision)),
    (   Decision = stop(Reason0)
    ->  Events = [],
        Reason = Reason0,
        Agent = Agent0,
        EnvF = Env0
    ;   decision_action(Decision, Agent0, Action, AgentD)
    ->  (   Step > Max
        ->  Events = [],
            Reason = bound,
            Agent = Agent0,
            EnvF = Env0
        ;   check_action(Check, Action),
            once(call(Env, Action, Env0, Outcome, Env1)),
            outcome_step(Outcome, Check, Action, Step, Max, Choose, Update,
                         Env, AgentD, Env1, Events, Reason, Agent, EnvF)
        )
    ;   type_error(online_decision, Decision)
    ).

decision_action(do(Action), Agent, Action, Agent).
decision_action(do(Action, Agent1), _, Action, Agent1).

outcome_step(fault(Why), _, Action, Step, _, _, _, _, Agent0, Env1,
             [event(Step, Action, fault(Why), Agent0)], fault(Why), Agent0, Env1) :-
    !.
outcome_step(ok(Result), Check, Action, Step, Max, Choose, Update, Env, Agent0,
             Env1, [event(Step, Action, Recorded, Agent1)|Events], Reason,
             Agent, EnvF) :-
    !,
    once(call(Update, Action, ok(Result), Agent0, Agent1)),
    recorded_outcome(Check, Action, ok(Result), Recorded),
    Step1 is Step + 1,
    loop(Step1, Max, Check, Choose, Update, Env, Agent1, Env1, Events, Reason,
         Agent, EnvF).
outcome_step(Outcome, _, _, _, _, _, _, _, _, _, _, _, _, _) :-
    type_error(online_outcome, Outcome).

check_action(none, _).
check_action(domain(D), Action) :-
    (   ground(Action),
        domain_action(D, Action)
    ->  true
    ;   throw(error(qgolog(undeclared_online_action(Action, D)), _))
    ).

recorded_outcome(none, _, Outcome, Outcome).
recorded_outcome(domain(D), Action, Outcome, Recorded) :-
    (   domain_senses(D, Action, Fluent)
    ->  Recorded = sensed(Fluent, Outcome)
    ;   Recorded = Outcome
    ).

%!  run_events(+Run, -Events:list) is det.
%!  run_stopped(+Run, -Reason) is det.
%!  run_agent(+Run, -Agent) is det.
%!  run_environment(+Run, -Env) is det.
%
%   The parts of a run of online_run/6.

run_events(run(Events, _, _, _), Events).
run_stopped(run(_, Reason, _, _), Reason).
run_agent(run(_, _, Agent, _), Agent).
run_environment(run(_, _, _, Env), Env).

%!  domain_update(+Domain, +Action, +Outcome, +State0, -State) is det.
%
%   The golog state after Action with Outcome `ok(Result)`: the causal
%   laws of Action applied to State0 (qgolog_golog_progress:state_after/4), then,
%   when Action is a sensing action, Result applied as IndiGolog applies
%   it (qgolog_golog_progress:state_sensed/5: senses(Action, Fluent) sets
%   Fluent to Result, senses/5 sets the fluents it names).

domain_update(Domain, Action, Outcome, State0, State) :-
    must_be(atom, Domain),
    state_after(Domain, Action, State0, State1),
    (   Outcome = ok(Result),
        domain_sensing_action(Domain, Action)
    ->  state_sensed(Domain, Action, Result, State1, State)
    ;   State = State1
    ).

%!  program_agent(+Domain, +Program, +State, -Agent) is det.
%
%   An agent that executes the Golog Program (user syntax, checked by
%   qgolog_golog_program:program_internal/4) online from State.

program_agent(Domain, Program, State, prog(Cx, Internal, Sit)) :-
    must_be(atom, Domain),
    run_context(Domain, main, [], Cx),
    initial_situation(Domain, State, Sit),
    program_internal(Domain, Program, top, Internal).

%!  program_decision(+Agent, -Decision) is det.
%
%   `stop(final)` when the remaining program may end here, else
%   `do(Action, Agent1)` for its first transition (Agent1 holds the rest of
%   the program), else `stop(stuck)`.

program_decision(prog(Cx, P, Sit), Decision) :-
    (   final(Cx, P, Sit)
    ->  Decision = stop(final)
    ;   trans(Cx, P, Sit, P1, Sit1, Step)
    ->  (   Step = act(Action)
        ->  Decision = do(Action, prog(Cx, P1, Sit))
        ;   program_decision(prog(Cx, P1, Sit1), Decision)
        )
    ;   Decision = stop(stuck)
    ).

%!  program_update(+Action, +Outcome, +Agent0, -Agent) is det.
%
%   The state progressed by Action and its sensing result
%   (domain_update/5); the remaining program is kept.

program_update(Action, Outcome, prog(Cx, P, sit(State0, I)),
               prog(Cx, P, sit(State, I))) :-
    context_domain(Cx, Domain),
    domain_update(Domain, Action, Outcome, State0, State).

%!  program_agent_state(+Agent, -State) is det.
%
%   The golog state of a program agent.

program_agent_state(prog(_, _, Sit), State) :-
    situation_state(Sit, State).

prolog:message(error(qgolog(undeclared_online_action(Action, Domain)), _)) -->
    [ 'The policy chose ~q, which is no action of the domain ~w.'-[Action, Domain] ].
