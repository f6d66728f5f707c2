:- module(test_graded_online, []).

/*  Graded sensing (graded_senses/2,3, qbelief/graded_sensing.pl), the
    simulated world of any graded domain (qbelief/graded_sim.pl) and
    `qgolog online --domain` on the tank, approach and moving-blocks
    graded domains.
*/

:- use_module(library(plunit)).
:- use_module(cli_capture).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/search)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/online)).
:- use_module(library(qgolog/qbelief/graded)).
:- use_module(library(qgolog/qbelief/graded_sim)).
:- use_module(library(qgolog/cli/qgolog)).

top_file(Rel, File) :-
    module_property(test_graded_online, file(Me)),
    file_directory_name(Me, TestDir),
    file_directory_name(TestDir, Top),
    directory_file_path(Top, Rel, File).

with_tank(D, Goal) :-
    with_tank(paper, D, Goal).

%   The tank under the belief model Model (with_graded_model/2).
with_tank(Model, D, Goal) :-
    top_file('domains/tank.pl', File),
    setup_call_cleanup(with_graded_model(Model, domain_load(File, D)),
                       once(Goal),
                       domain_unload(D)).

value(S, F, V) :-
    state_value(S, F, V).

level_degrees(S, Ds) :-
    findall(Q-V, ( member(Q, [empty, low, half, full]),
                   value(S, degree(level(tank), Q), V) ), Ds).

:- begin_tests(graded_sensing).

%   Seeing half resets the level's belief to half's prototype (G = 3,
%   position 6); the temperature is not touched.
test(sensing_resets_to_prototype) :-
    with_tank(D, ( initial_state(D, S0),
                   state_after(D, fill(tank), S0, S1),
                   state_sensed(D, read_level(tank), half, S1, S),
                   level_degrees(S1, Ds1),
                   level_degrees(S, Ds),
                   value(S, belief(level(tank)), B),
                   value(S, belief_position(level(tank)), P),
                   value(S, seen(level(tank)), Seen),
                   value(S1, belief_position(temp(tank)), T1),
                   value(S, belief_position(temp(tank)), T) )),
    assertion(Ds1 == [empty-0, low-2r3, half-1r3, full-0]),
    assertion(Ds == [empty-0, low-0, half-1, full-0]),
    assertion(B == half),
    assertion(P == 6),
    assertion(Seen == half),
    assertion(T1 == T).

test(sensing_other_quantity) :-
    with_tank(D, ( initial_state(D, S0),
                   state_sensed(D, read_temp(tank), warm, S0, S),
                   value(S, belief(temp(tank)), B),
                   value(S, belief_position(temp(tank)), P),
                   value(S, degree(temp(tank), warm), W),
                   value(S, degree(temp(tank), cold), C),
                   level_degrees(S0, L0),
                   level_degrees(S, L) )),
    assertion(B-P-W-C == warm-4-1-0),
    assertion(L0 == L).

%   A result that is no quality of the scale sets seen/1 only.
test(sensing_unknown_result) :-
    with_tank(D, ( initial_state(D, S0),
                   state_sensed(D, read_level(tank), overflowing, S0, S),
                   state_pairs(S0, P0),
                   state_pairs(S, P) )),
    subtract(P, P0, New),
    assertion(New == [seen(level(tank))-overflowing]).

%   The online executor's update applies senses/5 as well.
test(sensing_online_update) :-
    with_tank(D, ( initial_state(D, S0),
                   domain_update(D, read_level(tank), ok(full), S0, S),
                   value(S, belief(level(tank)), B),
                   value(S, belief_position(level(tank)), P) )),
    assertion(B-P == full-9).

%   The exact models condition on the reading (model_observe/6): after
%   one fill the level is 2..4 (low 2/3); the float gauge (noise 1/10)
%   reads half, which counts 3..7 can give: interval 3..4, half 1/2
%   (the tie goes to half); probability 3 (a border of low, seen half
%   one time in ten) and 4 (seen half nine times in ten): 1/10, 9/10.
test(sensing_exact_models) :-
    with_tank(interval, D,
              ( initial_state(D, S0),
                state_after(D, fill(tank), S0, S1),
                state_sensed(D, read_level(tank), half, S1, S),
                maplist(value(S), [belief_low(level(tank)), belief_high(level(tank)),
                                   belief(level(tank)), seen(level(tank))], VI),
                level_degrees(S, DI) )),
    assertion(VI == [3, 4, half, half]),
    assertion(DI == [empty-0, low-1r2, half-1r2, full-0]),
    with_tank(probability, DP,
              ( initial_state(DP, P0),
                state_after(DP, fill(tank), P0, P1),
                state_sensed(DP, read_level(tank), half, P1, P),
                maplist(value(P), [belief_distribution(level(tank)),
                                   belief(level(tank))], VP),
                level_degrees(P, DPs) )),
    assertion(VP == [[3-1r10, 4-9r10], half]),
    assertion(DPs == [empty-0, low-1r10, half-9r10, full-0]).

test(sensing_seen_only_for_sensed) :-
    with_tank(D, ( domain_fluents(D, Fs) )),
    include([F]>>(F = seen(_)), Fs, Seen),
    assertion(Seen == [seen(level(tank)), seen(temp(tank))]).

:- end_tests(graded_sensing).

bad_domain(Line, Text) :-
    format(string(Text),
           "t(1).~nprim_action(look(T)) :- t(T).~ngraded(h(T), scale(paper)) :- t(T).~n~w~nproc(main, [look(1)]).~n",
           [Line]).

refused_domain(Line, Message) :-
    bad_domain(Line, Text),
    tmp_file(bad, F0),
    file_name_extension(F0, pl, File),
    setup_call_cleanup(open(File, write, S), write(S, Text), close(S)),
    call_cleanup(cli_run([run, File], Status, _, Err), delete_file(File)),
    assertion(Status == 2),
    format(string(Expected), "ERROR: ~w:4: ~w", [File, Message]),
    assertion(sub_string(Err, 0, _, _, Expected)).

:- begin_tests(graded_sensing_errors).

test(sensing_undeclared_quantity) :-
    refused_domain("graded_senses(look(T), w(T)).",
                   "w(_) is not a declared graded quantity (declare it with graded/2).").

test(sensing_bad_noise) :-
    refused_domain("graded_senses(look(T), h(T), noise(0.7)).",
                   "the sensor noise noise(0.7) of a graded_senses declaration must be noise(E) with E a number at least 0 and below 0.5.").

test(sensing_noise_not_wrapped) :-
    refused_domain("graded_senses(look(T), h(T), 0.1).",
                   "the sensor noise 0.1 of a graded_senses declaration").

test(sensing_undeclared_action) :-
    refused_domain("graded_senses(peek(T), h(T)).",
                   "peek(_) is not a declared primitive action.").

test(sensing_bad_action) :-
    refused_domain("graded_senses(3, h(T)).",
                   "the sensing action 3 of a graded_senses declaration must be an action term").

test(sensing_two_quantities_one_action) :-
    refused_domain("graded_senses(look(T), h(T)). graded(w(T), scale(paper)) :- t(T). graded_senses(look(T), w(T)).",
                   "look(A) would sense both h(A) and w(A); a sensing action returns one quality").

%   The declarations are checked the same under the exact models.
test(sensing_exact_model_bad_noise) :-
    refused_domain("graded_senses(look(T), h(T), noise(0.7)). graded_model(interval).",
                   "the sensor noise noise(0.7) of a graded_senses declaration must be noise(E)").

test(sensing_exact_model_undeclared) :-
    refused_domain("graded_senses(look(T), w(T)). graded_model(probability).",
                   "w(_) is not a declared graded quantity (declare it with graded/2).").

:- end_tests(graded_sensing_errors).

%   world(+Truth, +Options, -World, -Domain) inside with_tank.

tank_world(D, Truth, Options, W) :-
    graded_world_initial(D, [true(Truth)|Options], W).

seen_at_4(D, Noise, Qs) :-
    findall(Q,
            ( between(1, 200, Seed),
              tank_world(D, [level(tank)-4, temp(tank)-0], [seed(Seed)|Noise], W0),
              graded_world_step(read_level(tank), W0, ok(Q), _) ),
            Qs).

run_steps(Actions, W0, Results, W) :-
    run_steps_(Actions, W0, Results, W).

run_steps_([], W, [], W).
run_steps_([A|As], W0, [R|Rs], W) :-
    graded_world_step(A, W0, ok(R), W1),
    run_steps_(As, W1, Rs, W).

%   A gauge h on the paper scale that may go up unless believed large.
up_text(Model, Text) :-
    format(string(Text),
           "t(1).~nprim_action(up(T)) :- t(T).~ngraded(h(T), scale(paper)) :- t(T).~ngraded_model(~w).~ngraded_effect(up(T), h(T), 1).~nposs(up(T), neg(believed(h(T), large))).~ngraded_initially(h(1), medium).~nproc(main, [up(1)]).~n",
           [Model]).

with_up(Model, D, Goal) :-
    up_text(Model, Text),
    tmp_file(up, F0),
    file_name_extension(F0, pl, File),
    setup_call_cleanup(open(File, write, S), write(S, Text), close(S)),
    setup_call_cleanup(domain_load(File, D), once(Goal),
                       ( domain_unload(D), delete_file(File) )).

:- begin_tests(graded_world).

%   Pumping in cold water: level +1, temperature -1 saturating at 0.
test(world_effects_and_saturation) :-
    with_tank(D, ( tank_world(D, [level(tank)-3, temp(tank)-1], [], W0),
                   run_steps([fill(tank), fill(tank)], W0, Rs, W),
                   graded_world_truth(W, T),
                   graded_world_log(W, Log) )),
    assertion(Rs == [true, true]),
    assertion(T == [level(tank)-5, temp(tank)-0]),
    assertion(Log == [[level(tank)-4, temp(tank)-0], [level(tank)-5, temp(tank)-0]]).

%   The heater's effect is conditional (not believed empty): on the
%   truth, an empty tank does not warm.
test(world_conditional_effect_on_truth) :-
    with_tank(D, ( tank_world(D, [level(tank)-0, temp(tank)-0], [], W0),
                   run_steps([heat(tank)], W0, R1, W1),
                   graded_world_truth(W1, T1),
                   tank_world(D, [level(tank)-1, temp(tank)-0], [], V0),
                   run_steps([heat(tank)], V0, R2, V1),
                   graded_world_truth(V1, T2) )),
    assertion(R1-T1 == [true]-[level(tank)-0, temp(tank)-0]),
    assertion(R2-T2 == [true]-[level(tank)-1, temp(tank)-1]).

%   The precondition on the truth: draining a truly empty tank, or
%   filling a truly full one, fails and changes nothing.
test(world_precondition_on_truth) :-
    with_tank(D, ( tank_world(D, [level(tank)-0, temp(tank)-2], [], W0),
                   run_steps([drain(tank)], W0, R1, W1),
                   graded_world_truth(W1, T1),
                   tank_world(D, [level(tank)-7, temp(tank)-2], [], V0),
                   run_steps([fill(tank), drain(tank)], V0, R2, V1),
                   graded_world_truth(V1, T2) )),
    assertion(R1-T1 == [failed]-[level(tank)-0, temp(tank)-2]),
    assertion(R2-T2 == [failed, true]-[level(tank)-6, temp(tank)-2]).

%   Above the top of the scale the sensor sees the top quality.
test(world_step_is_deterministic) :-
    with_tank(D, ( tank_world(D, [level(tank)-4, temp(tank)-2], [slip(0.5)], W0),
                   forall(member(A, [fill(tank), drain(tank), heat(tank),
                                     read_level(tank), read_temp(tank)]),
                          ( call_cleanup(graded_world_step(A, W0, _, _), Det = true),
                            assertion(Det == true) )) )).

test(world_above_top_seen_as_top) :-
    with_tank(D, ( tank_world(D, [level(tank)-12, temp(tank)-0], [], W0),
                   run_steps([read_level(tank), drain(tank), read_level(tank)], W0, Rs, W),
                   graded_world_truth(W, T) )),
    assertion(Rs == [full, true, full]),
    assertion(T == [level(tank)-11, temp(tank)-0]).

%   Border noise 0.1 at level 4 (the lowest count of half): seen low
%   about one time in ten; reproducible; an override noise(0) is exact.
test(world_sensor_noise) :-
    with_tank(D, ( seen_at_4(D, [], Qs1),
                   seen_at_4(D, [], Qs2),
                   seen_at_4(D, [noise(0)], Qs3) )),
    assertion(Qs1 == Qs2),
    aggregate_all(count, member(low, Qs1), Low),
    aggregate_all(count, member(half, Qs1), Half),
    assertion(Low + Half =:= 200),
    assertion(between(8, 34, Low)),
    assertion(\+ memberchk(low, Qs3)).

test(world_slip) :-
    with_tank(D, findall(R-T,
                         ( between(1, 40, Seed),
                           tank_world(D, [level(tank)-3, temp(tank)-0],
                                      [seed(Seed), slip(0.5)], W0),
                           graded_world_step(fill(tank), W0, ok(R), W),
                           graded_world_truth(W, [level(tank)-T, _]) ),
                         RTs)),
    assertion(forall(member(R-T, RTs), ( R == slipped, T == 3 ; R == true, T == 4 ))),
    aggregate_all(count, member(slipped-_, RTs), Slipped),
    assertion(between(8, 32, Slipped)).

%   Without true values the truth is drawn within the initial quality:
%   level low (1-3), temperature cold (0).
test(world_initial_truth_drawn) :-
    with_tank(D, findall(L-T,
                         ( between(1, 30, Seed),
                           graded_world_initial(D, [seed(Seed)], W),
                           graded_world_truth(W, [level(tank)-L, temp(tank)-T]) ),
                         LTs)),
    assertion(forall(member(L-T, LTs), ( between(1, 3, L), T == 0 ))),
    sort(LTs, Distinct),
    assertion(length(Distinct, 3)).

%   Under the exact models the world's truth state believes the true
%   count exactly: up_text/2 is a gauge h (below).  True 12 is large
%   (certain): up fails; true 8 and 13 (above the top: degree_above 1,
%   belief above) go up.
test(world_exact_truth_state, [forall(member(M, [interval, probability]))]) :-
    with_up(M, D,
            findall(N-R-T,
                    ( member(N, [8, 12, 13]),
                      graded_world_initial(D, [true([h(1)-N])], W0),
                      graded_world_step(up(1), W0, ok(R), W),
                      graded_world_truth(W, [h(1)-T]) ),
                    Rs)),
    assertion(Rs == [8-true-9, 12-failed-12, 13-true-14]).

%   The tank's preconditions on the truth under the exact models.
test(world_exact_tank_preconditions, [forall(member(M, [interval, probability]))]) :-
    with_tank(M, D, ( tank_world(D, [level(tank)-0, temp(tank)-2], [], W0),
                      run_steps([drain(tank), fill(tank), heat(tank)], W0, Rs, W),
                      graded_world_truth(W, T) )),
    assertion(Rs == [failed, true, true]),
    assertion(T == [level(tank)-1, temp(tank)-2]).

test(world_unknown_quantity,
     [error(qgolog(graded_sim_unknown_quantity(level(mug), [level(tank), temp(tank)])))]) :-
    with_tank(D, tank_world(D, [level(mug)-1], [], _)).

test(world_bad_count, [error(qgolog(graded_sim_bad_count(level(tank), -1)))]) :-
    with_tank(D, tank_world(D, [level(tank)-(-1)], [], _)).

test(world_bad_slip, [error(qgolog(bad_slip(1.5)))]) :-
    with_tank(D, tank_world(D, [], [slip(1.5)], _)).

test(world_bad_noise, [error(qgolog(bad_noise(0.6)))]) :-
    with_tank(D, tank_world(D, [], [noise(0.6)], _)).

:- end_tests(graded_world).

online(Rel, Proc, Options, R) :-
    top_file(Rel, File),
    graded_online(File, Proc, Options, R).

event_actions(R, As) :-
    maplist([E, A]>>get_dict(action, E, A), R.events, As).

:- begin_tests(graded_online).

test(tank_offline_plan) :-
    with_tank(D, search_program(D, plan, [], R)),
    assertion(R = found([fill(tank), fill(tank), heat(tank), heat(tank),
                         heat(tank), heat(tank)], _, _)).

%   The run of docs/GRADED.md: level 1 is seen low (prototype 3), so the
%   first plan leaves it at 3; the robot reads low and warm, plans again
%   (two more units of cold water cool it to cool, two heats).
test(tank_control_replans) :-
    online('domains/tank.pl', control,
           [true([level(tank)-1, temp(tank)-0]), seed(1)], R),
    event_actions(R, As),
    assertion(As == ["read_level(tank)", "read_temp(tank)",
                     "fill(tank)", "fill(tank)", "heat(tank)", "heat(tank)",
                     "heat(tank)", "heat(tank)",
                     "read_level(tank)", "read_temp(tank)",
                     "fill(tank)", "fill(tank)", "heat(tank)", "heat(tank)",
                     "read_level(tank)", "read_temp(tank)"]),
    nth1(9, R.events, E9),
    assertion(E9.result == low),
    assertion(E9.truth.'level(tank)' == 3),
    assertion(R.stopped == "final"),
    dict_pairs(R.truth, _, Truth),
    assertion(Truth == ['level(tank)'-5, 'temp(tank)'-4]),
    assertion(R.steps == 16).

%   From drawn truths and a noisy float gauge, the robot always ends
%   believing the goal; the exact thermometer makes the temperature
%   truly warm, the level is at most one unit off half.
test(tank_control_many_seeds) :-
    forall(between(1, 12, Seed),
           ( online('domains/tank.pl', control, [seed(Seed)], R),
             assertion(R.stopped == "final"),
             L = R.truth.'level(tank)',
             T = R.truth.'temp(tank)',
             assertion(between(3, 7, L)),
             assertion(between(3, 4, T)),
             last(R.events, Last),
             assertion(Last.result == warm)
           )).

%   The run of docs/GRADED.md under the probability model: level 1 is
%   seen low (1..3, the gauge's borders 1 and 3 seen low 9 times in
%   10: 9/28, 10/28, 9/28), three fills make it certainly half (4..6),
%   three heats warm (3); both readings agree, the goal is believed.
test(tank_control_probability) :-
    online('domains/tank.pl', control,
           [true([level(tank)-1, temp(tank)-0]), seed(1), model(probability)], R),
    event_actions(R, As),
    assertion(As == ["read_level(tank)", "read_temp(tank)",
                     "fill(tank)", "fill(tank)", "fill(tank)",
                     "heat(tank)", "heat(tank)", "heat(tank)",
                     "read_level(tank)", "read_temp(tank)"]),
    R.events = [E1|_],
    assertion(E1.beliefs.'level(tank)'.counts == "1:9/28 2:5/14 3:9/28"),
    nth1(3, R.events, E3),
    assertion(E3.beliefs.'level(tank)'.degrees.half =:= 9/28),
    last(R.events, E10),
    assertion(E10.beliefs.'level(tank)'.counts == "4:81/262 5:50/131 6:81/262"),
    assertion(E10.beliefs.'temp(tank)'.counts == "3:1"),
    assertion(R.stopped == "final"),
    dict_pairs(R.truth, _, Truth),
    assertion(Truth == ['level(tank)'-4, 'temp(tank)'-3]).

%   The noisy gauge reads half at level 3 (seed 20): of 1..3 (initially
%   low) only the border count 3 can look half, so the interval robot
%   knows the level exactly (counts "3", still low), and one fill makes
%   it half.
test(tank_noisy_reading_interval) :-
    online('domains/tank.pl', control,
           [true([level(tank)-3, temp(tank)-0]), seed(20), model(interval)], R),
    R.events = [E1|_],
    assertion(E1.result == half),
    assertion(E1.beliefs.'level(tank)'.counts == "3"),
    assertion(E1.beliefs.'level(tank)'.belief == low),
    assertion(R.steps == 8),
    dict_pairs(R.truth, _, Truth),
    assertion(Truth == ['level(tank)'-4, 'temp(tank)'-3]).

%   Under the exact models (no slip, the declared noise) the robot ends
%   certain of the goal, and the truth is in it: level half (4..6),
%   temperature warm (3..4).
test(tank_control_exact_many_seeds, [forall(member(M, [interval, probability]))]) :-
    forall(between(1, 8, Seed),
           ( online('domains/tank.pl', control, [seed(Seed), model(M)], R),
             assertion(R.stopped == "final"),
             assertion(between(4, 6, R.truth.'level(tank)')),
             assertion(between(3, 4, R.truth.'temp(tank)'))
           )).

%   The paper's Table 3 through the graded domain, online against the
%   true counts 7 2 0 11 6: the final counts of the paper.
test(blocks_graded_table3_online) :-
    online('domains/moving_blocks_graded.pl', main,
           [true([height(1)-7, height(2)-2, height(3)-0, height(4)-11, height(5)-6])], R),
    assertion(R.stopped == "final"),
    assertion(R.steps == 9),
    assertion(R.failed == 0),
    dict_pairs(R.truth, _, Pairs),
    assertion(Pairs == ['height(1)'-4, 'height(2)'-3, 'height(3)'-8,
                        'height(4)'-8, 'height(5)'-3]).

%   Column 1 truly empty although seen medium: its three moves fail in
%   the world (nothing moves), the plan goes on (DESIGN.md).
test(blocks_graded_failed_moves) :-
    online('domains/moving_blocks_graded.pl', main,
           [true([height(1)-0, height(2)-2, height(3)-0, height(4)-11, height(5)-6])], R),
    assertion(R.failed == 3),
    dict_pairs(R.truth, _, Pairs),
    assertion(Pairs == ['height(1)'-0, 'height(2)'-2, 'height(3)'-6,
                        'height(4)'-8, 'height(5)'-3]).

:- end_tests(graded_online).

:- begin_tests(graded_online_cli).

test(cli_tank_text) :-
    top_file('domains/tank.pl', File),
    cli_run([online, '--domain', File, '--proc', control,
             '--true', 'level(tank)=1,temp(tank)=0', '--seed', '1'], 0, Out),
    assertion(sub_string(Out, _, _, _, "True at the end: level(tank)=5 temp(tank)=4\n")),
    assertion(sub_string(Out, _, _, _, "Steps: 16 (failed: 0, slipped: 0)")),
    assertion(sub_string(Out, _, _, _, "level(tank): half (half 0.67, low 0.33); temp(tank): cold (cold 0.50, cool 0.50)")).

test(cli_tank_json) :-
    top_file('domains/tank.pl', File),
    cli_run([online, '--domain', File, '--proc', control, '--seed', '4',
             '--format', json], 0, Out),
    atom_json_dict(Out, R, []),
    assertion(R.stopped == "final"),
    R.events = [E1|_],
    assertion(E1.action == "read_level(tank)").

test(cli_tank_model_probability) :-
    top_file('domains/tank.pl', File),
    cli_run([online, '--domain', File, '--proc', control, '--model', probability,
             '--true', 'level(tank)=1,temp(tank)=0', '--seed', '1'], 0, Out),
    assertion(sub_string(Out, _, _, _, "True at the end: level(tank)=4 temp(tank)=3\n")),
    assertion(sub_string(Out, _, _, _, "Steps: 10 (failed: 0, slipped: 0)")),
    assertion(sub_string(Out, _, _, _, "level(tank): low (half 0.32, low 0.68); temp(tank): cold (cold 1)")).

test(cli_model_unknown) :-
    top_file('domains/tank.pl', File),
    cli_run([online, '--domain', File, '--model', fuzzy], 2, _, Err),
    assertion(sub_string(Err, _, _, _, "Unknown belief model fuzzy (the models are: paper, interval, probability).")).

%   A domain of an exact model (graded_model/1 in the file) runs online.
test(cli_exact_model_domain) :-
    up_text(probability, Text),
    tmp_file(exact, F0),
    file_name_extension(F0, pl, File),
    setup_call_cleanup(open(File, write, S), write(S, Text), close(S)),
    call_cleanup(cli_run([online, '--domain', File, '--true', 'h(1)=6'], Status, Out),
                 delete_file(File)),
    assertion(Status == 0),
    assertion(sub_string(Out, _, _, _, "h(1): medium (large 0.25, medium 0.75)")),
    assertion(sub_string(Out, _, _, _, "True at the end: h(1)=7\n")).

%   A world noisier than the declared thermometer (exact) contradicts
%   the interval belief: one sentence, exit 2.
test(cli_exact_inconsistent_observation) :-
    top_file('domains/tank.pl', File),
    cli_run([online, '--domain', File, '--proc', control, '--model', interval,
             '--noise', '0.3', '--seed', '1'], 2, _, Err),
    assertion(sub_string(Err, _, _, _, "Seeing temp(tank) as cool is impossible under the belief (counts 0..0): the sensor or the world contradicts the belief model.")),
    split_string(Err, "\n", "", Ls),
    exclude(==(""), Ls, [_]).

test(cli_unknown_quantity) :-
    top_file('domains/tank.pl', File),
    cli_run([online, '--domain', File, '--true', 'level(mug)=1'], 2, _, Err),
    assertion(sub_string(Err, _, _, _, "level(mug) is not a graded quantity of the domain (it has: level(tank), temp(tank)).")).

test(cli_bad_true_syntax) :-
    top_file('domains/tank.pl', File),
    cli_run([online, '--domain', File, '--true', 'level(tank)=1,'], 2, _, Err),
    assertion(sub_string(Err, _, _, _, "Bad true values level(tank)=1, in --true")).

test(cli_not_graded) :-
    top_file('domains/counter.pl', File),
    cli_run([online, '--domain', File], 2, _, Err),
    assertion(sub_string(Err, _, _, _, "The domain declares no graded quantity")).

test(cli_scenario_true_string) :-
    top_file('domains/tank.pl', Dom),
    format(string(Text),
           "{\"domain\": \"~w\", \"proc\": \"control\", \"true\": \"level(tank)=1,temp(tank)=0\", \"seed\": 1}",
           [Dom]),
    tmp_file(scen, F0),
    file_name_extension(F0, json, File),
    setup_call_cleanup(open(File, write, S), write(S, Text), close(S)),
    call_cleanup(cli_run([online, '--scenario', File], Status, Out), delete_file(File)),
    assertion(Status == 0),
    assertion(sub_string(Out, _, _, _, "True at the end: level(tank)=5 temp(tank)=4\n")).

test(cli_scenario_model) :-
    top_file('domains/tank.pl', Dom),
    format(string(Text),
           "{\"domain\": \"~w\", \"proc\": \"control\", \"true\": \"level(tank)=1,temp(tank)=0\", \"model\": \"probability\"}",
           [Dom]),
    tmp_file(scen, F0),
    file_name_extension(F0, json, File),
    setup_call_cleanup(open(File, write, S), write(S, Text), close(S)),
    call_cleanup(cli_run([online, '--scenario', File], Status, Out), delete_file(File)),
    assertion(Status == 0),
    assertion(sub_string(Out, _, _, _, "True at the end: level(tank)=4 temp(tank)=3\n")).

:- end_tests(graded_online_cli).
