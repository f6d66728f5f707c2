:- module(test_online_view, []).

/*  The online robot's decisions are pinned, and its look-ahead is
    checked against its own updates.

    - Decision sequences: runs of the robot on pairs of bench_online's
      sample of the paper's full setting (pairs drawn with seed 1; the
      simulated world seeded with the pair's number), without noise
      (interval model) and with noise 0.1 (probability model), each
      action with the intent it commits to and the outcome, and the
      stop.  The vectors were recorded with the policy as it was before
      its decisions were made fast (commit c92f964), so a faster policy
      must decide exactly as the old one did.  They cover probes
      without noise (pairs 88, 119, 42, 183), probes under noise with
      their settling looks (148, 150) and the last gamble (90, 148).
    - Views (qgolog_blocks_online_view): on seeded random runs, a view's
      moves, observation outcomes, quality outcomes and supports equal
      the agent's own (agent_after/4, observation_outcomes/3,
      quality_outcomes/3 and model_dist/3), and its chances of success
      (view_success/2, others_table/3 with column_success/5) equal the
      robust planner's p_success; along a probe's moves the table of
      the other columns made from a rest table (rest_table/4,
      others_table/5) is the one made afresh.
    - Success tables (qgolog_blocks_robust:success_table/5): on random
      distributions, the success probability of two groups of columns
      equals robust_plan_distributions/4's p_success.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(random)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/interval), [ quality_bounds/4 ]).
:- use_module(library(qgolog/blocks/online)).
:- use_module(library(qgolog/blocks/online_belief)).
:- use_module(library(qgolog/blocks/online_probe)).
:- use_module(library(qgolog/blocks/online_view)).
:- use_module(library(qgolog/blocks/robust)).
:- use_module(library(qgolog/blocks/sim_env)).
:- use_module(tier).

                 /*******************************
                 *      PINNED DECISIONS        *
                 *******************************/

%   decisions(Noise, Pair, Counts, Goal, Decisions): recorded with the
%   policy of commit c92f964 (observation cost 0.05, confidence 0.99, at
%   most 100 actions).  Each decision is do(Action, Outcome),
%   do(Action, Intent, Outcome) when the policy revised its intent, or
%   stop(Reason).
decisions(0, 88, [10,7,3,2,12], [large,small,zero,zero,large],
    [ do(observe(1),ok(large))
    , do(observe(2),ok(medium))
    , do(observe(3),ok(small))
    , do(observe(4),ok(small))
    , do(observe(5),ok(large))
    , do(move(3,1),[move(3,1),observe(3)],ok(true))
    , do(observe(3),ok(small))
    , do(move(1,2),[move(1,2),observe(2)],ok(true))
    , do(observe(2),ok(medium))
    , do(move(1,4),[move(1,4),observe(4)],ok(true))
    , do(observe(4),ok(small))
    , do(move(2,1),ok(true))
    , do(move(3,2),[move(3,2),move(3,2),observe(2)],ok(true))
    , do(move(3,2),ok(true))
    , do(observe(2),ok(large))
    , stop(unreachable)
    ]).
decisions(0, 119, [5,6,2,10,7], [large,zero,small,large,zero],
    [ do(observe(1),ok(medium))
    , do(observe(2),ok(medium))
    , do(observe(3),ok(small))
    , do(observe(4),ok(large))
    , do(observe(5),ok(medium))
    , do(move(2,1),ok(true))
    , do(move(2,1),ok(true))
    , do(move(2,1),ok(true))
    , do(move(2,1),ok(true))
    , do(move(2,1),[move(2,1),observe(2)],ok(true))
    , do(observe(2),ok(small))
    , do(move(1,3),[move(1,3),observe(3)],ok(true))
    , do(observe(3),ok(small))
    , do(move(1,5),[move(1,5),observe(5)],ok(true))
    , do(observe(5),ok(medium))
    , do(move(2,1),ok(true))
    , do(move(2,3),[move(2,3),observe(3)],ok(false))
    , do(move(1,2),[move(1,2),move(1,2),move(1,2),observe(1)],ok(true))
    , do(move(1,2),ok(true))
    , do(move(1,2),ok(true))
    , do(observe(1),ok(medium))
    , do(move(2,1),ok(true))
    , do(observe(1),ok(medium))
    , do(move(2,1),ok(true))
    , do(observe(1),ok(medium))
    , do(move(2,1),ok(true))
    , do(move(5,1),ok(true))
    , do(move(5,1),ok(true))
    , do(observe(5),ok(medium))
    , do(move(5,1),ok(true))
    , do(observe(5),ok(medium))
    , do(move(5,3),ok(true))
    , do(observe(3),ok(small))
    , do(move(5,3),ok(true))
    , do(observe(3),ok(medium))
    , stop(unreachable)
    ]).
decisions(0, 42, [4,6,11,3,9], [small,large,zero,zero,large],
    [ do(observe(1),ok(small))
    , do(observe(2),ok(medium))
    , do(observe(3),ok(large))
    , do(observe(4),ok(small))
    , do(observe(5),ok(large))
    , do(move(3,1),ok(true))
    , do(move(3,1),ok(true))
    , do(move(3,2),ok(true))
    , do(move(3,2),ok(true))
    , do(move(3,2),ok(true))
    , do(move(3,2),ok(true))
    , do(move(4,1),[move(4,1),move(4,1),move(4,1),observe(1)],ok(true))
    , do(move(4,1),ok(true))
    , do(move(4,1),ok(true))
    , do(observe(1),ok(large))
    , stop(unreachable)
    ]).
decisions(0, 183, [9,11,3,4,4], [small,large,zero,zero,large],
    [ do(observe(1),ok(large))
    , do(observe(2),ok(large))
    , do(observe(3),ok(small))
    , do(observe(4),ok(small))
    , do(observe(5),ok(small))
    , do(move(1,5),ok(true))
    , do(move(1,5),ok(true))
    , do(move(1,5),ok(true))
    , do(move(1,5),ok(true))
    , do(move(1,5),ok(true))
    , do(move(1,5),ok(true))
    , do(move(3,5),ok(true))
    , do(move(4,5),ok(true))
    , do(observe(3),ok(small))
    , do(observe(1),ok(small))
    , do(move(4,1),[move(4,1),observe(4)],ok(true))
    , do(observe(4),ok(small))
    , do(observe(1),ok(small))
    , do(move(3,1),[move(3,1),observe(3)],ok(true))
    , do(observe(3),ok(small))
    , do(move(3,1),[move(3,1),observe(3)],ok(true))
    , do(observe(3),ok(zero))
    , do(move(4,1),[move(4,1),observe(4)],ok(true))
    , do(observe(4),ok(small))
    , do(move(2,1),[move(2,1),move(2,1),move(2,1),observe(2)],ok(true))
    , do(move(2,1),ok(true))
    , do(move(2,1),ok(true))
    , do(observe(2),ok(medium))
    , do(move(1,2),ok(true))
    , do(observe(2),ok(large))
    , do(move(1,2),ok(true))
    , do(move(1,2),ok(true))
    , do(move(1,2),ok(true))
    , do(move(5,1),[move(5,1),observe(5)],ok(true))
    , do(observe(5),ok(large))
    , stop(unreachable)
    ]).
decisions(0.1, 88, [10,7,3,2,12], [large,small,zero,zero,large],
    [ do(observe(1),ok(large))
    , do(observe(2),ok(medium))
    , do(observe(3),ok(small))
    , do(observe(4),ok(small))
    , do(observe(5),ok(large))
    , do(observe(1),ok(large))
    , do(observe(2),ok(medium))
    , do(move(2,1),ok(true))
    , do(observe(5),ok(large))
    , do(observe(3),ok(small))
    , do(move(3,5),ok(true))
    , do(observe(4),ok(small))
    , do(observe(3),ok(small))
    , do(observe(3),ok(small))
    , do(observe(2),ok(medium))
    , stop(unreachable)
    ]).
decisions(0.1, 90, [11,1,12,10,2], [small,zero,medium,large,medium],
    [ do(observe(1),ok(large))
    , do(observe(2),ok(small))
    , do(observe(3),ok(large))
    , do(observe(4),ok(large))
    , do(observe(5),ok(small))
    , do(observe(4),ok(large))
    , do(observe(5),ok(small))
    , do(observe(1),ok(large))
    , do(move(1,4),ok(true))
    , do(observe(1),ok(large))
    , do(observe(1),ok(large))
    , do(move(1,5),ok(true))
    , do(observe(5),ok(small))
    , do(observe(5),ok(small))
    , do(observe(1),ok(large))
    , do(observe(1),ok(large))
    , do(move(1,5),ok(true))
    , do(observe(5),ok(small))
    , do(observe(5),ok(small))
    , do(observe(1),ok(medium))
    , do(observe(1),ok(medium))
    , do(observe(1),ok(medium))
    , do(move(1,5),ok(true))
    , do(observe(5),ok(medium))
    , do(observe(5),ok(medium))
    , do(observe(5),ok(medium))
    , do(move(1,5),ok(true))
    , do(move(1,5),ok(true))
    , do(observe(1),ok(medium))
    , do(move(1,5),ok(true))
    , do(observe(2),ok(small))
    , do(observe(3),ok(large))
    , do(observe(5),ok(medium))
    , do(observe(1),ok(small))
    , do(observe(4),ok(large))
    , do(move(2,4),[gambled],ok(true))
    , do(move(3,4),ok(true))
    , do(observe(3),ok(large))
    , stop(unreachable)
    ]).
decisions(0.1, 148, [3,11,1,12,9], [small,large,large,small,small],
    [ do(observe(1),ok(small))
    , do(observe(2),ok(large))
    , do(observe(3),ok(small))
    , do(observe(4),ok(large))
    , do(observe(5),ok(large))
    , do(observe(1),ok(small))
    , do(observe(4),ok(large))
    , do(move(4,1),ok(true))
    , do(observe(4),ok(large))
    , do(observe(1),ok(small))
    , do(observe(1),ok(small))
    , do(observe(4),ok(large))
    , do(move(4,1),ok(true))
    , do(observe(4),ok(large))
    , do(observe(1),ok(medium))
    , do(observe(2),ok(large))
    , do(observe(4),ok(large))
    , do(move(2,1),[move(2,1),settle(2,8)],ok(true))
    , do(observe(2),ok(large))
    , do(observe(2),ok(large))
    , do(move(1,2),[],ok(true))
    , do(move(2,1),[move(2,1),move(2,1),settle(2,8)],ok(true))
    , do(move(2,1),ok(true))
    , do(observe(2),ok(large))
    , do(observe(2),ok(large))
    , do(move(1,2),[],ok(true))
    , do(move(1,2),ok(true))
    , do(observe(3),ok(small))
    , do(move(4,3),ok(true))
    , do(observe(3),ok(small))
    , do(observe(3),ok(small))
    , do(observe(4),ok(large))
    , do(observe(4),ok(large))
    , do(move(4,3),ok(true))
    , do(observe(3),ok(small))
    , do(observe(3),ok(small))
    , do(move(4,3),ok(true))
    , do(observe(3),ok(small))
    , do(observe(5),ok(large))
    , do(observe(3),ok(small))
    , do(observe(3),ok(small))
    , do(move(4,3),ok(true))
    , do(observe(3),ok(medium))
    , do(move(4,3),ok(true))
    , do(move(4,3),ok(true))
    , do(move(5,3),ok(true))
    , do(observe(5),ok(medium))
    , do(observe(1),ok(medium))
    , do(observe(5),ok(medium))
    , do(observe(1),ok(medium))
    , do(move(1,3),ok(true))
    , do(observe(5),ok(medium))
    , do(move(5,3),ok(true))
    , do(move(5,3),ok(true))
    , do(move(5,3),ok(true))
    , do(observe(5),ok(medium))
    , do(move(5,4),ok(true))
    , do(observe(1),ok(small))
    , do(observe(5),ok(small))
    , do(move(4,2),[gambled],ok(true))
    , do(observe(4),ok(small))
    , stop(uncertain)
    ]).
decisions(0.1, 150, [8,9,7,10,3], [small,large,small,large,small],
    [ do(observe(1),ok(medium))
    , do(observe(2),ok(large))
    , do(observe(3),ok(medium))
    , do(observe(4),ok(large))
    , do(observe(5),ok(small))
    , do(observe(2),ok(medium))
    , do(observe(2),ok(large))
    , do(observe(2),ok(large))
    , do(observe(2),ok(large))
    , do(observe(1),ok(medium))
    , do(move(1,2),ok(true))
    , do(observe(1),ok(medium))
    , do(observe(1),ok(medium))
    , do(move(1,2),ok(true))
    , do(observe(1),ok(medium))
    , do(observe(1),ok(medium))
    , do(move(1,2),ok(true))
    , do(observe(4),ok(large))
    , do(observe(5),ok(small))
    , do(observe(3),ok(medium))
    , do(move(3,5),ok(true))
    , do(observe(5),ok(small))
    , do(observe(5),ok(small))
    , do(observe(3),ok(medium))
    , do(observe(3),ok(medium))
    , do(move(4,1),[move(4,1),settle(4,8)],ok(true))
    , do(observe(4),ok(large))
    , do(observe(4),ok(large))
    , do(move(1,4),[],ok(true))
    , do(observe(1),ok(small))
    , do(move(3,5),ok(true))
    , do(observe(3),ok(medium))
    , do(observe(5),ok(medium))
    , do(observe(5),ok(medium))
    , do(observe(5),ok(medium))
    , do(move(4,1),[move(4,1),move(4,1),settle(4,8)],ok(true))
    , do(move(4,1),ok(true))
    , do(observe(4),ok(medium))
    , do(observe(4),ok(medium))
    , do(observe(4),ok(medium))
    , do(move(1,4),[],ok(true))
    , do(observe(4),ok(large))
    , do(observe(3),ok(medium))
    , do(move(1,4),ok(true))
    , do(observe(1),ok(medium))
    , do(observe(1),ok(medium))
    , do(observe(1),ok(medium))
    , do(move(3,4),ok(true))
    , do(move(5,4),ok(true))
    , do(observe(1),ok(medium))
    , stop(unreachable)
    ]).

%   The robot's run on a pair, recorded as decisions/5 lists it.
pair_decisions(Noise, Pair, Counts, Goal, Decisions) :-
    paper_scale(Scale),
    (   Noise =:= 0
    ->  Model = interval
    ;   Model = probability
    ),
    online_agent(Scale, Model, Noise, 0.05, 0.99, Goal, Agent0),
    sim_env_initial(Scale, Counts, Noise, Pair, Env0),
    run_decisions(100, Agent0, Env0, Decisions).

run_decisions(0, _, _, [bound]) :-
    !.
run_decisions(Steps, Agent0, Env0, [D|Ds]) :-
    agent_decision(Agent0, Decision),
    (   Decision = stop(Reason)
    ->  D = stop(Reason),
        Ds = []
    ;   (   Decision = do(Action, Agent1)
        ->  Agent1 = agent(_, _, _, _, _, _, _, _, Intent),
            D = do(Action, Intent, Outcome)
        ;   Decision = do(Action),
            Agent1 = Agent0,
            D = do(Action, Outcome)
        ),
        sim_env_step(Action, Env0, Outcome, Env1),
        agent_after(Action, Outcome, Agent1, Agent2),
        Steps1 is Steps - 1,
        run_decisions(Steps1, Agent2, Env1, Ds)
    ).

:- begin_tests(online_pinned_decisions).

test(pinned_decisions, [forall(decisions(Noise, Pair, Counts, Goal, Expected))]) :-
    pair_decisions(Noise, Pair, Counts, Goal, Decisions),
    assertion(Decisions == Expected).

:- end_tests(online_pinned_decisions).

                 /*******************************
                 *            VIEWS             *
                 *******************************/

%   random_agent_states(+Model, +Noise, +Seed, -Agents): the agent after
%   each action of a random run (random true counts 0..12 and goal on
%   the paper's scale, 5 columns, every column observed first, then 12
%   random observations and moves) against the simulated world.
random_agent_states(Model, Noise, Seed, Agents) :-
    paper_scale(Scale),
    set_random(seed(Seed)),
    scale_quality_names(Scale, Names),
    length(Counts, 5),
    maplist([C]>>random_between(0, 12, C), Counts),
    length(Goal, 5),
    maplist({Names}/[G]>>random_member(G, Names), Goal),
    online_agent(Scale, Model, Noise, 0.05, 0.99, Goal, A0),
    sim_env_initial(Scale, Counts, Noise, Seed, E0),
    findall(observe(C), between(1, 5, C), Looks),
    length(Random, 12),
    maplist([Act]>>random_action(Act), Random),
    append(Looks, Random, Actions),
    foldl(act, Actions, A0-E0-[], _-_-RAgents),
    RAgents = [_|_],
    reverse(RAgents, All),
    All = [_, _, _, _|Agents].

random_action(Action) :-
    (   maybe
    ->  random_between(1, 5, C),
        Action = observe(C)
    ;   random_between(1, 5, F),
        random_between(1, 4, T0),
        (   T0 >= F
        ->  T is T0 + 1
        ;   T = T0
        ),
        Action = move(F, T)
    ).

act(Action, A0-E0-As, A-E-[A|As]) :-
    sim_env_step(Action, E0, Outcome, E),
    agent_after(Action, Outcome, A0, A).

view_case(Model, Noise, Agent) :-
    tier_cases(1, 40, N),
    between(1, N, Seed),
    random_agent_states(Model, Noise, Seed, Agents),
    member(Agent, Agents).

view_matches_agent(Model, Noise) :-
    forall(view_case(Model, Noise, A),
           ( agent_view(A, V),
             forall(between(1, 5, C), column_views_match(A, V, C)),
             forall(( between(1, 5, F), between(1, 5, T), F =\= T ),
                    ( moves_match(A, V, F, T),
                      rest_tables_match(V, F, T)
                    )),
             view_success(V, P),
             V = view(S, _, _, G, _, Dists),
             robust_plan_distributions(S, Dists, G, R),
             assertion(P == R.p_success)
           )).

column_views_match(A, V, C) :-
    A = agent(_, Model, _, _, _, _, _, _, _),
    observation_outcomes(A, C, O0),
    maplist({Model}/[P-B, P-D]>>model_dist(Model, B, D), O0, Expected),
    view_outcomes(V, C, O1),
    assertion(O1 == Expected),
    quality_outcomes(A, C, Q0),
    maplist({Model}/[P-B, P-D]>>model_dist(Model, B, D), Q0, QExpected),
    view_quality_outcomes(V, C, Q1),
    assertion(Q1 == QExpected),
    maplist([P-D, P-(L-H)]>>( D = [L-_|_], last(D, H-_) ), Expected, Supports),
    view_supports(V, C, S1),
    assertion(S1 == Supports),
    others_table(V, C, Table),
    V = view(Scale, _, _, Goal, _, Dists),
    forall(member(_-D1, Expected),
           ( column_success(V, C, D1, Table, P1),
             replace_nth1(C, Dists, D1, Dists1),
             robust_plan_distributions(Scale, Dists1, Goal, R1),
             assertion(P1 == R1.p_success)
           )).

moves_match(A, V, F, T) :-
    view_dists(V, Dists),
    nth1(F, Dists, DF),
    (   last(DF, High-_), High > 0
    ->  agent_after(move(F, T), ok(true), A, A1),
        agent_view(A1, V1),
        view_after(move(F, T), ok(true), V, W1),
        assertion(W1 == V1)
    ;   true
    ),
    (   DF = [0-_|_]
    ->  agent_after(move(F, T), ok(false), A, A2),
        agent_view(A2, V2),
        view_after(move(F, T), ok(false), V, W2),
        assertion(W2 == V2)
    ;   true
    ).

%   Along a probe's moves from F to T (up to 3, while they can work),
%   the table of the columns but F made from the rest table of F and T
%   (rest_table/4, made before the moves) is the one made afresh.
rest_tables_match(V, F, T) :-
    rest_table(V, F, T, Rest),
    rest_walk(3, V, F, T, Rest).

rest_walk(K, V, F, T, Rest) :-
    others_table(V, F, Fresh),
    others_table(V, F, T, Rest, Table),
    assertion(Table == Fresh),
    view_dists(V, Dists),
    nth1(F, Dists, DF),
    (   K > 0,
        last(DF, High-_),
        High > 0
    ->  view_after(move(F, T), ok(true), V, V1),
        K1 is K - 1,
        rest_walk(K1, V1, F, T, Rest)
    ;   true
    ).

:- begin_tests(online_view).

test(view_matches_interval_agent) :-
    view_matches_agent(interval, 0).

test(view_matches_interval_agent_under_noise) :-
    view_matches_agent(interval, 0.1).

test(view_matches_probability_agent) :-
    view_matches_agent(probability, 0).

test(view_matches_probability_agent_under_noise) :-
    view_matches_agent(probability, 0.1).

:- end_tests(online_view).

                 /*******************************
                 *        SUCCESS TABLES        *
                 *******************************/

%   A random count distribution: 1 to 6 consecutive counts from 0..14
%   with random weights.
random_distribution(Dist) :-
    random_between(0, 14, Low),
    random_between(0, 5, Width),
    High is Low + Width,
    findall(N-W, ( between(Low, High, N), random_between(1, 5, W) ), Weighted),
    foldl([_-W, S0, S]>>(S is S0 + W), Weighted, 0, Z),
    maplist({Z}/[N-W, N-P]>>(P is W rdiv Z), Weighted, Dist).

%   Columns and goals: Dists, Goal, and the split into the first Cut
%   columns and the rest.
random_columns(Dists, Goal, Cut) :-
    paper_scale(S),
    scale_quality_names(S, Names),
    random_between(1, 6, N),
    length(Dists, N),
    maplist([D]>>random_distribution(D), Dists),
    length(Goal, N),
    maplist({Names}/[G]>>random_member(G, Names), Goal),
    random_between(0, N, Cut).

:- begin_tests(online_success_tables).

test(two_groups_give_robust_success) :-
    paper_scale(S),
    set_random(seed(7)),
    tier_cases(300, 5000, N),
    forall(between(1, N, _),
           ( random_columns(Dists, Goal, Cut),
             length(D1, Cut), append(D1, D2, Dists),
             length(G1, Cut), append(G1, G2, Goal),
             success_table(S, D1, G1, T1),
             success_table(S, D2, G2, T2),
             tables_success_probability(T1, T2, P),
             robust_success_probability(S, Dists, Goal, P0),
             robust_plan_distributions(S, Dists, Goal, R),
             assertion(P == R.p_success),
             assertion(P0 == R.p_success)
           )).

%   A table pruned to the sums one column can balance still gives the
%   robust success probability with that column.
test(pruned_table_gives_robust_success) :-
    paper_scale(S),
    set_random(seed(8)),
    tier_cases(300, 5000, N),
    forall(between(1, N, _),
           ( random_columns(Dists, Goal, _),
             length(Dists, K),
             random_between(1, K, C),
             nth1(C, Dists, DC, DOthers),
             nth1(C, Goal, GC, GOthers),
             DC = [L-_|_], last(DC, H-_),
             quality_bounds(S, GC, GL, GH),
             Low is GL - H, High is GH - L,
             success_table(S, DOthers, GOthers, Low-High, TOthers),
             success_table(S, [DC], [GC], TC),
             tables_success_probability(TC, TOthers, P),
             robust_plan_distributions(S, Dists, Goal, R),
             assertion(P == R.p_success)
           )).

test(success_table_of_no_columns) :-
    paper_scale(S),
    success_table(S, [], [], T),
    assertion(T == [0-1]).

%   A column of 1 or 2 blocks (1/2 each), goal small (1..4): changed by
%   -1 only 2 blocks end in the goal, by 3 only 1 block does, by 0..2
%   both do; changes outside -1..3 never succeed.
test(success_table_values) :-
    paper_scale(S),
    success_table(S, [[1-1r2, 2-1r2]], [small], T),
    assertion(T == [-1-1r2, 0-1, 1-1, 2-1, 3-1r2]),
    success_table(S, [[1-1r2, 2-1r2]], [small], 0-1, T1),
    assertion(T1 == [-1-1r2, 0-1]).

:- end_tests(online_success_tables).
