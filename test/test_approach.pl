:- module(test_approach, []).

/*  The second graded-belief domain: a robot approaching an object seen as
    touching / near / far (domains/approach.pl, prolog/qgolog/approach/).
*/

:- use_module(library(plunit)).
:- use_module(cli_capture).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/search)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/approach/sim)).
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
    state_value(State, far(cup), F),
    state_value(State, near(cup), N),
    state_value(State, touching(cup), T).

approach(Proc, Options, R) :-
    top_file('domains/approach.pl', File),
    approach_online(File, Proc, Options, R).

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

test(approach_careful_needs_sensing) :-
    with_domain(D, search_program(D, careful, [], R)),
    assertion(R = no_execution(_)).

%   The degrees are the paper's triangular model on the distance scale:
%   after k steps from the far prototype (8), the position is 8 - k.
test(approach_degrees_are_triangular) :-
    distance_scale(Scale),
    forall(between(0, 8, K),
           ( with_domain(D, ( forward_n(D, K, S), degrees(S, Ds) )),
             P is 8 - K,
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

test(approach_no_blocks_code) :-
    top_file('prolog/qgolog/approach', Dir),
    directory_files(Dir, Entries),
    forall(( member(E, Entries), file_name_extension(_, pl, E) ),
           ( directory_file_path(Dir, E, F),
             read_file_to_string(F, Text, []),
             assertion(\+ sub_string(Text, _, _, _, "blocks/")) )),
    top_file('domains/approach.pl', DF),
    read_file_to_string(DF, DText, []),
    assertion(\+ sub_string(DText, _, _, _, "library(")).

:- end_tests(approach_domain).

same_degree(Ds, Q-D) :-
    memberchk(Q-V, Ds),
    assertion(V =:= D).

:- begin_tests(approach_online).

test(approach_careful_from_every_distance) :-
    forall(between(0, 8, D0),
           ( approach(careful, [distance(D0)], R),
             assertion(R.stopped == "final"),
             assertion(R.holding == true),
             assertion(R.distance == 0)
           )).

test(approach_careful_with_slip) :-
    forall(between(1, 6, Seed),
           ( approach(careful, [distance(7), slip(0.3), seed(Seed)], R),
             assertion(R.holding == true)
           )).

%   With border noise the sensor may report touching at distance 1: the
%   grasp then fails (the run is still well-formed).
test(approach_careful_with_noise) :-
    forall(between(1, 6, Seed),
           ( approach(careful, [distance(7), slip(0.3), noise(0.2), seed(Seed)], R),
             assertion(R.stopped == "final"),
             assertion(( R.holding == true ; R.distance =:= 1 ))
           )).

test(approach_open_loop_fooled_by_slip) :-
    approach(main, [distance(8), slip(0.5), seed(3)], R),
    assertion(R.stopped == "final"),
    assertion(R.distance > 0),
    assertion(R.holding == false).

test(approach_reproducible) :-
    approach(careful, [distance(6), slip(0.3), noise(0.1), seed(2)], R1),
    approach(careful, [distance(6), slip(0.3), noise(0.1), seed(2)], R2),
    assertion(R1.events =@= R2.events).

test(approach_sensing_sets_fluent) :-
    approach(careful, [distance(3)], R),
    R.events = [First|_],
    assertion(First.action == "look(cup)"),
    assertion(First.result == near),
    assertion(First.state.'seen(cup)' == near).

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
    assertion(sub_string(Out, _, _, _, "holding the object: true")).

test(approach_cli_online_domain) :-
    top_file('domains/approach.pl', File),
    cli([online, '--domain', File, '--proc', careful, '--distance', '4',
         '--format', json], 0, Out),
    assertion(sub_string(Out, _, _, _, "\"holding\":true")).

:- end_tests(approach_cli).
