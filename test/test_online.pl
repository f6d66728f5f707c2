:- module(test_online, []).

/*  The online executor (qgolog_golog_online), the moving-blocks online policy
    (qgolog_blocks_online), its simulated environment (qgolog_blocks_sim_env) and the
    `qgolog online` command.
*/

:- use_module(library(plunit)).
:- use_module(cli_capture).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/golog/online)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/online)).
:- use_module(library(qgolog/blocks/sim_env)).
:- use_module(library(qgolog/blocks/world)).
:- use_module(library(qgolog/cli/qgolog)).
:- use_module(library(http/json)).

                 /*******************************
                 *   A TOY AGENT AND WORLD      *
                 *******************************/

%   The agent counts up to 3 with inc actions; the world echoes the
%   number of incs done so far.
count_choose(N, Decision) :-
    (   N >= 3
    ->  Decision = stop(done)
    ;   Decision = do(inc)
    ).

count_update(inc, ok(_), N0, N) :-
    N is N0 + 1.

count_env(inc, E0, ok(E), E) :-
    E is E0 + 1.

broken_env(inc, E0, Outcome, E0) :-
    (   E0 >= 1
    ->  Outcome = fault(broken)
    ;   Outcome = ok(0)
    ).

broken_env_after_one(inc, E0, Outcome, E) :-
    (   E0 >= 1
    ->  Outcome = fault(broken),
        E = E0
    ;   Outcome = ok(E0),
        E is E0 + 1
    ).

never_stop(_, do(inc)).

bad_choose(_, whatever).

intent_choose(N, Decision) :-
    (   N >= 2
    ->  Decision = stop(done)
    ;   Decision = do(inc, 10)
    ).

:- begin_tests(online_executor).

test(online_policy_stops) :-
    online_run(count_choose, count_update, count_env, 0-0, [], Run),
    run_stopped(Run, done),
    run_events(Run, Events),
    assertion(Events == [event(1, inc, ok(1), 1), event(2, inc, ok(2), 2),
                         event(3, inc, ok(3), 3)]),
    run_agent(Run, 3),
    run_environment(Run, 3).

test(online_step_bound) :-
    online_run(never_stop, count_update, count_env, 0-0, [max_steps(4)], Run),
    run_stopped(Run, bound),
    run_events(Run, Events),
    length(Events, 4).

test(online_fault_keeps_events) :-
    online_run(never_stop, count_update, broken_env_after_one, 0-0, [], Run),
    run_stopped(Run, fault(broken)),
    run_events(Run, [event(1, inc, ok(0), 1), event(2, inc, fault(broken), 1)]).

test(online_decision_revises_agent) :-
    online_run(intent_choose, count_update, count_env, 0-0, [], Run),
    run_agent(Run, 11),
    run_events(Run, [event(1, inc, ok(1), 11)]).

test(online_bad_decision, [error(type_error(online_decision, whatever))]) :-
    online_run(bad_choose, count_update, count_env, 0-0, [], _).

test(online_undeclared_action, [error(qgolog(undeclared_online_action(inc, _)))]) :-
    setup_call_cleanup(
        domain_from_clauses(toy, [prim_action(dec), poss(dec, true),
                                  prim_fluent(n), initially(n, 0)], D),
        online_run(count_choose, count_update, count_env, 0-0, [domain(D)], _),
        domain_unload(D)).

test(online_sensing_recorded) :-
    setup_call_cleanup(
        domain_from_clauses(toy, [prim_action(inc), poss(inc, true),
                                  prim_fluent(n), senses(inc, n),
                                  initially(n, 0)], D),
        ( online_run(count_choose, count_update, count_env, 0-0, [domain(D)], Run),
          run_events(Run, [event(1, inc, sensed(n, ok(1)), 1)|_])
        ),
        domain_unload(D)).

:- end_tests(online_executor).

                 /*******************************
                 *     THE BLOCKS ROBOT         *
                 *******************************/

width2(S) :-
    width_scale(2, [zero, small, large], S).

achievable(S, Counts, Goal) :-
    sum_list(Counts, T),
    foldl(goal_range(S), Goal, 0-0, L-H),
    T >= L,
    T =< H.

goal_range(S, Q, L0-H0, L-H) :-
    scale_quality_interval(S, Q, A, B),
    L is L0 + A,
    H is H0 + B.

count_0_4(X) :-
    between(0, 4, X).

width2_quality(Q) :-
    member(Q, [zero, small, large]).

%   A setting of N columns on the width-2 scale with an achievable goal.
setting(N, Counts, Goal) :-
    width2(S),
    length(Counts, N),
    length(Goal, N),
    maplist(count_0_4, Counts),
    maplist(width2_quality, Goal),
    achievable(S, Counts, Goal).

run_setting(Model, Counts, Goal, R) :-
    width2(S),
    online_solve(_{scale:S, goal:Goal, model:Model, noise:0,
                   observe_cost:0.05, max_steps:80, initial:Counts, seed:1},
                 R).

reaches_goal(Model, Counts-Goal) :-
    run_setting(Model, Counts, Goal, R),
    R.stopped == goal,
    forall(member(A, R.achieved), A == true).

paper_request(Extra, Request) :-
    paper_scale(S),
    Base = _{scale:S, goal:[large, zero, small, small, large],
             model:interval, noise:0, observe_cost:0.05, max_steps:100,
             initial:[5, 3, 0, 7, 10], seed:7},
    Request = Base.put(Extra).

:- begin_tests(online_blocks).

test(online_all_two_column_settings_interval) :-
    findall(C-G, setting(2, C, G), Cases),
    length(Cases, 71),
    exclude(reaches_goal(interval), Cases, Failed),
    assertion(Failed == []).

test(online_all_two_column_settings_probability) :-
    findall(C-G, setting(2, C, G), Cases),
    exclude(reaches_goal(probability), Cases, Failed),
    assertion(Failed == []).

%   Every 25th of the 1103 three-column settings (all of them pass too,
%   but take a minute).
test(online_three_column_settings) :-
    findall(C-G, setting(3, C, G), Cases),
    length(Cases, 1103),
    findall(Case, ( nth1(I, Cases, Case), I mod 25 =:= 1 ), Sample),
    exclude(reaches_goal(interval), Sample, Failed),
    assertion(Failed == []).

test(online_probability_with_noise) :-
    width2(S),
    online_solve(_{scale:S, goal:[zero, large, small], model:probability,
                   noise:0.2, observe_cost:0.05, max_steps:60,
                   initial:[2, 1, 2], seed:5}, R),
    assertion(memberchk(R.stopped, [goal, uncertain, bound])),
    length(R.events, N),
    assertion(N =< 60).

test(online_unreachable) :-
    run_setting(interval, [1, 1], [large, large], R),
    assertion(R.stopped == unreachable),
    assertion(R.moves == 0).

test(online_table5_reaches_all_columns) :-
    paper_request(_{}, Req),
    online_solve(Req, R),
    assertion(R.stopped == goal),
    assertion(R.achieved == [true, true, true, true, true]),
    assertion(R.observations >= 5),
    R.events = [First|_],
    assertion(First.action == observe),
    assertion(First.seen == medium).

test(online_result_keys) :-
    paper_request(_{}, Req),
    online_solve(Req, R),
    forall(member(K, [events, final, achieved, moves, observations, stopped]),
           assertion(get_dict(K, R, _))),
    sim_env_initial(Req.scale, [5, 3, 0, 7, 10], 0, 7, Env0),
    findall(A, ( member(E, R.events), event_action(E, A) ), Actions),
    foldl(replay, Actions, Env0, Env),
    sim_env_counts(Env, Counts),
    assertion(Counts == R.final).

test(online_noise_reproducible) :-
    paper_request(_{noise:0.1, seed:11, initial:[5, 3, 8], goal:[large, zero, small]}, Req),
    online_solve(Req, R1),
    online_solve(Req, R2),
    assertion(R1.events =@= R2.events),
    assertion(R1.final == R2.final).

test(online_noise_seed_matters) :-
    findall(Seen,
            ( between(1, 8, Seed),
              sim_env_initial(_{name:s, qualities:[q(zero,0,0), q(small,1,4), q(medium,5,8)]},
                              [5], 0.4, Seed, E0),
              sim_env_step(observe(1), E0, ok(Seen), _)
            ),
            Seens),
    sort(Seens, Distinct),
    assertion(Distinct == [medium, small]).

test(online_noiseless_sensor_is_exact) :-
    paper_scale(S),
    sim_env_initial(S, [0, 1, 4, 5, 8, 9, 12], 0, 3, E0),
    foldl(observe_column, [1, 2, 3, 4, 5, 6, 7], Seen, E0, _),
    observe_counts(S, [0, 1, 4, 5, 8, 9, 12], Expected),
    assertion(Seen == Expected).

test(online_failed_move_proves_empty) :-
    width2(S),
    online_agent(S, interval, 0, 0.05, [zero, small], A0),
    agent_after(observe(1), ok(small), A0, A1),
    agent_after(observe(2), ok(small), A1, A2),
    agent_after(move(1, 2), ok(true), A2, A3),
    agent_after(move(1, 2), ok(false), A3, A4),
    agent_beliefs(A4, [iv(0, 0, zero), iv(2, 3, _)]).

test(online_bad_model, [error(qgolog(online_model(paper)))]) :-
    width2(S),
    online_agent(S, paper, 0, 0.05, [zero], _).

:- end_tests(online_blocks).

event_action(E, Action) :-
    (   get_dict(from, E, F)
    ->  get_dict(to, E, T),
        Action = move(F, T)
    ;   get_dict(column, E, C),
        Action = observe(C)
    ).

replay(Action, E0, E) :-
    sim_env_step(Action, E0, _, E).

observe_column(C, Q, E0, E) :-
    sim_env_step(observe(C), E0, ok(Q), E).

                 /*******************************
                 *            CLI               *
                 *******************************/

cli(Argv, Status, Out) :-
    cli_run(Argv, Status, Out).

:- begin_tests(online_cli).

test(online_cli_text) :-
    cli([online, '--initial', '5,3,0,7,10', '--goal', 'L,Z,S,S,L'], 0, Out),
    assertion(sub_string(Out, _, _, _, "Stopped: goal")),
    assertion(sub_string(Out, _, _, _, "Achieved: yes yes yes yes yes")).

test(online_cli_json) :-
    cli([online, '--initial', '5,3,0', '--goal', 'L,Z,S',
         '--noise', '0.1', '--seed', '7', '--format', json], _, Out),
    atom_json_dict(Out, D, []),
    forall(member(K, [events, final, achieved, moves, observations, stopped]),
           assertion(get_dict(K, D, _))).

test(online_cli_bad_noise) :-
    cli([online, '--initial', '5,3', '--goal', 'L,Z', '--noise', '0.5'], 2, _).

test(online_cli_negative_noise) :-
    cli([online, '--initial', '5,3', '--goal', 'L,Z', '--noise', '-0.1'], 2, _).

test(online_cli_unknown_model) :-
    cli([online, '--initial', '5,3', '--goal', 'L,Z', '--model', foo], 2, _).

test(online_cli_paper_model_rejected) :-
    cli([online, '--initial', '5,3', '--goal', 'L,Z', '--model', paper], 2, _).

test(online_cli_bad_flag) :-
    cli([online, '--initial', '5,3', '--goal', 'L,Z', '--bogus', '1'], 2, _).

test(online_cli_bad_cost) :-
    cli([online, '--initial', '5,3', '--goal', 'L,Z', '--observe-cost', '-1'], 2, _).

test(online_cli_bound_exit_1) :-
    cli([online, '--initial', '5,3,0,7,10', '--goal', 'L,Z,S,S,L',
         '--max-steps', '3'], 1, Out),
    assertion(sub_string(Out, _, _, _, "Stopped: bound")).

:- end_tests(online_cli).
