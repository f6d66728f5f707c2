:- module(test_approach, []).

/*  The second graded-belief domain: a robot approaching an object seen as
    touching / near / far (domains/approach.pl, written on graded
    declarations), run offline and online against the generic simulated
    world of graded domains (qbelief/graded_sim.pl).
*/

:- use_module(library(plunit)).
:- use_module(cli_capture).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(yall)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/search)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/qbelief/graded)).
:- use_module(library(qgolog/qbelief/graded_sim)).
:- use_module(library(qgolog/cli/qgolog)).

top_file(Rel, File) :-
    module_property(test_approach, file(Me)),
    file_directory_name(Me, TestDir),
    file_directory_name(TestDir, Top),
    directory_file_path(Top, Rel, File).

with_domain(D, Goal) :-
    top_file('domains/approach.pl', File),
    setup_call_cleanup(domain_load(File, D),
                       once(Goal),
                       domain_unload(D)).

forward_n(D, N, State) :-
    initial_state(D, S0),
    length(Fs, N),
    maplist(=(forward(cup)), Fs),
    foldl(step(D), Fs, S0, State).

step(D, A, S0, S) :-
    state_after(D, A, S0, S).

degrees(State, [far-F, near-N, touching-T]) :-
    state_value(State, degree(distance(cup), far), F),
    state_value(State, degree(distance(cup), near), N),
    state_value(State, degree(distance(cup), touching), T).

distance_scale(scale{name:distance,
                     qualities:[q(touching, 0, 0), q(near, 1, 4), q(far, 5, 8)]}).

approach(Proc, Options, R) :-
    top_file('domains/approach.pl', File),
    graded_online(File, Proc, Options, R).

:- begin_tests(approach_domain).

test(approach_main_plan) :-
    with_domain(D, search_program(D, main, [], R)),
    R = found(Actions, _, _),
    length(Forwards, 8),
    maplist(=(forward(cup)), Forwards),
    append(Forwards, [grasp(cup)], Expected),
    assertion(Actions == Expected).

test(approach_reach_near) :-
    with_domain(D, search_program(D, reach(near), [], R)),
    assertion(R = found([forward(cup), forward(cup), forward(cup)], _, _)).

%   Offline the results of look(cup) are unknown, so the looks change no
%   belief: careful's plan is main's with a look before every step.
test(approach_careful_offline_looks_change_nothing) :-
    with_domain(D, search_program(D, careful, [], R)),
    R = found(Actions, _, _),
    findall([forward(cup), look(cup)], between(1, 8, _), Pairs),
    append(Pairs, Steps),
    append([[look(cup)], Steps, [grasp(cup)]], Expected),
    assertion(Actions == Expected).

%   The generated degrees are the paper's triangular model on the
%   distance scale: after k steps from the far prototype (8), the
%   position is 8 - k.
test(approach_degrees_are_triangular) :-
    distance_scale(Scale),
    forall(between(0, 8, K),
           ( with_domain(D, ( forward_n(D, K, S), degrees(S, Ds),
                              state_value(S, belief_position(distance(cup)), P0) )),
             P is 8 - K,
             assertion(P0 =:= P),
             position_degrees(Scale, P, Expected),
             maplist(same_degree(Ds), Expected)
           )).

test(approach_back_saturates_at_far) :-
    with_domain(D, ( initial_state(D, S0),
                     state_after(D, back(cup), S0, S1),
                     assertion(S1 == S0) )).

test(approach_grasp_needs_certainty) :-
    with_domain(D, ( forward_n(D, 7, S7),
                     assertion(\+ action_possible(D, grasp(cup), S7)),
                     state_after(D, forward(cup), S7, S8),
                     assertion(action_possible(D, grasp(cup), S8)) )).

%   look(cup) declared by graded_senses: seeing near resets the belief to
%   near's prototype (position 4, degree 1), and seen(cup) holds it.
test(approach_look_resets_to_prototype) :-
    with_domain(D, ( forward_n(D, 2, S2),
                     state_sensed(D, look(cup), near, S2, S),
                     degrees(S, Ds),
                     state_value(S, belief(distance(cup)), B),
                     state_value(S, belief_position(distance(cup)), P),
                     state_value(S, seen(distance(cup)), Seen) )),
    assertion(Ds == [far-0, near-1, touching-0]),
    assertion(B == near),
    assertion(P == 4),
    assertion(Seen == near).

test(approach_no_hand_coded_code) :-
    top_file('prolog/qgolog/approach', Dir),
    assertion(\+ exists_directory(Dir)),
    top_file('domains/approach.pl', DF),
    read_file_to_string(DF, DText, []),
    assertion(\+ sub_string(DText, _, _, _, "library(")),
    assertion(\+ sub_string(DText, _, _, _, "causal_val")).

:- end_tests(approach_domain).

same_degree(Ds, Q-D) :-
    memberchk(Q-V, Ds),
    assertion(V =:= D).

:- begin_tests(approach_online).

test(approach_careful_from_every_distance) :-
    forall(between(0, 8, D0),
           ( approach(careful, [true([distance(cup)-D0])], R),
             assertion(R.stopped == "final"),
             assertion(R.fluents.'holding(cup)' == true),
             assertion(R.truth.'distance(cup)' == 0),
             assertion(R.failed =< 1)
           )).

%   Distance 2, exact sensor: look near, step, look near, step, look
%   touching, grasp.
test(approach_careful_run) :-
    approach(careful, [true([distance(cup)-2])], R),
    maplist([E, A-Res-T]>>( A = E.action, Res = E.result,
                            T = E.truth.'distance(cup)' ), R.events, Steps),
    assertion(Steps == ["look(cup)"-near-2, "forward(cup)"-true-1,
                        "look(cup)"-near-1, "forward(cup)"-true-0,
                        "look(cup)"-touching-0, "grasp(cup)"-true-0]),
    R.events = [First|_],
    assertion(First.beliefs.'distance(cup)'.belief == near),
    assertion(First.beliefs.'distance(cup)'.degrees.near =:= 1).

test(approach_careful_with_slip) :-
    forall(between(1, 6, Seed),
           ( approach(careful, [true([distance(cup)-7]), slip(0.3), seed(Seed)], R),
             assertion(R.fluents.'holding(cup)' == true)
           )),
    findall(S,
            ( between(1, 6, Seed),
              approach(careful, [true([distance(cup)-7]), slip(0.3), seed(Seed)], R),
              get_dict(slipped, R, S) ),
            Slips),
    sum_list(Slips, Total),
    assertion(Total > 0).

%   With border noise the sensor may report touching at distance 1: the
%   grasp then fails in the world (the run is still well-formed).
test(approach_careful_with_noise) :-
    forall(between(1, 6, Seed),
           ( approach(careful, [true([distance(cup)-7]), slip(0.3), noise(0.2), seed(Seed)], R),
             assertion(R.stopped == "final"),
             assertion(( R.fluents.'holding(cup)' == true
                       ; R.truth.'distance(cup)' =:= 1, R.failed >= 1 ))
           )).

test(approach_open_loop_fooled_by_slip) :-
    approach(main, [true([distance(cup)-8]), slip(0.5), seed(3)], R),
    assertion(R.stopped == "final"),
    assertion(R.truth.'distance(cup)' > 0),
    assertion(R.fluents.'holding(cup)' == false),
    last(R.events, Last),
    assertion(Last.action == "grasp(cup)"),
    assertion(Last.result == failed).

test(approach_reproducible) :-
    approach(careful, [true([distance(cup)-6]), slip(0.3), noise(0.1), seed(2)], R1),
    approach(careful, [true([distance(cup)-6]), slip(0.3), noise(0.1), seed(2)], R2),
    assertion(R1.events =@= R2.events).

%   Without a true value the distance is drawn within far (5-8), the
%   quality the cup is first seen as.
test(approach_initial_truth_drawn_within_far) :-
    findall(D0,
            ( between(1, 20, Seed),
              approach(careful, [seed(Seed), max_steps(1)], R),
              R.events = [E|_],
              D0 = E.truth.'distance(cup)' ),
            Ds),
    assertion(forall(member(D, Ds), between(5, 8, D))),
    sort(Ds, Distinct),
    length(Distinct, N),
    assertion(N >= 3).

test(approach_bad_slip, [error(qgolog(bad_slip(1)))]) :-
    approach(careful, [slip(1)], _).

:- end_tests(approach_online).

cli(Argv, Status, Out) :-
    cli_run(Argv, Status, Out).

:- begin_tests(approach_cli).

test(approach_cli_run_main) :-
    top_file('domains/approach.pl', File),
    cli([run, File, '--proc', main], 0, Out),
    split_string(Out, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    length(Lines, 9),
    assertion(last(Lines, "grasp(cup)")).

test(approach_cli_online_scenario) :-
    top_file('scenarios/approach.json', File),
    cli([online, '--scenario', File], 0, Out),
    assertion(sub_string(Out, _, _, _, "True at the end: distance(cup)=0 holding(cup)=true")).

test(approach_cli_online_domain) :-
    top_file('domains/approach.pl', File),
    cli([online, '--domain', File, '--proc', careful, '--true', 'distance(cup)=4',
         '--format', json], 0, Out),
    atom_json_dict(Out, R, []),
    assertion(R.fluents.'holding(cup)' == true),
    assertion(R.steps == 10).

:- end_tests(approach_cli).
