:- module(test_experiments, []).

/*  Tests of the experiments: the factored counts equal brute-force
    simulation with qgolog_blocks_world:execute_plan/4 for every (observation,
    goal) pair of small settings; whole experiments agree; the bound;
    bad settings; reports; the SVG plots are well-formed XML.
    Small settings only, so that the file runs in a few seconds.
*/

:- use_module(library(qgolog/experiments/success)).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(sgml)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/blocks/world)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/count)).
:- use_module(library(qgolog/experiments/granularity)).
:- use_module(library(qgolog/experiments/report)).

%   Every pair of a setting: the factored counts equal brute force.
pairs_agree(Options) :-
    experiment_setting([jobs(1)|Options], S),
    setting_planner(S, P),
    setting_observations(S, Os),
    Scale = S.scale,
    forall(( member(O, Os), member(G, Os) ),
           ( planner_plan(P, O, G, Plan, _),
             quality_box(Scale, O, Boxes),
             quality_box(Scale, G, Goals),
             plan_counts(Boxes, Goals, Plan, C1),
             plan_counts_brute(Boxes, Goals, Plan, C2),
             (   C1 == C2
             ->  true
             ;   format(user_error, "~w ~w ~w: ~w /= ~w~n", [O, G, Plan, C1, C2]),
                 fail
             )
           )).

%   Random plans (any moves, also from columns believed empty) on random
%   boxes: the factored counts equal brute force.
random_plans_agree(N) :-
    set_random(seed(7)),
    forall(between(1, N, _),
           ( random_between(2, 4, C),
             length(Boxes, C),
             maplist([L-H]>>( random_between(0, 3, L),
                              random_between(0, 3, D1),
                              H is L + D1 ), Boxes),
             length(Goals, C),
             maplist([L2-H2]>>( random_between(0, 5, L2),
                              random_between(0, 3, D2),
                              H2 is L2 + D2 ), Goals),
             random_between(0, 8, NM),
             length(Plan, NM),
             maplist({C}/[move(X, Y)]>>( random_between(1, C, X),
                                         repeat,
                                         random_between(1, C, Y),
                                         Y =\= X, !
                                       ), Plan),
             plan_counts(Boxes, Goals, Plan, C1),
             plan_counts_brute(Boxes, Goals, Plan, C2),
             assertion(C1 == C2)
           )).

experiment_counts(Options, RunOptions, Counts) :-
    experiment_setting(Options, S),
    success_experiment(S, RunOptions, R),
    Counts = R.counts.

:- begin_tests(experiment_counts).

test(factored_equals_brute_2_columns_width_1) :-
    pairs_agree([columns(2), max(4), width(1), planner(brute)]).
test(factored_equals_brute_2_columns_width_2) :-
    pairs_agree([columns(2), max(6), width(2), planner(brute)]).
test(factored_equals_brute_3_columns_width_2) :-
    pairs_agree([columns(3), max(4), width(2), planner(brute)]).
test(factored_equals_brute_3_columns_width_3) :-
    pairs_agree([columns(3), max(6), width(3), planner(brute)]).
test(factored_equals_brute_random_plans) :-
    random_plans_agree(300).
test(factored_equals_brute_robust) :-
    pairs_agree([columns(2), max(4), width(2), model(probability)]).
test(example) :-
    plan_counts([5-8, 1-4], [1-4, 5-8], [move(1,2), move(1,2), move(1,2)], C),
    assertion(C == counts(16, 9, [12, 12], 0, 0)).
test(failures_propagate) :-
    % column 2 is empty, so move(2,3) fails whenever move(1,2) did.
    plan_counts([0-1, 0-0, 0-0], [0-0, 0-0, 1-1], [move(1,2), move(2,3)], C),
    plan_counts_brute([0-1, 0-0, 0-0], [0-0, 0-0, 1-1], [move(1,2), move(2,3)], C),
    assertion(C == counts(2, 1, [2, 2, 1], 1, 2)).
test(box_sums) :-
    box_sums([1-4, 0-0, 5-8], S),
    sums_between(S, 7, 9, N),
    assertion(N =:= 9),
    sums_between(S, 0, 100, All),
    assertion(All =:= 16),
    sums_between(S, 13, 20, None),
    assertion(None =:= 0).

:- end_tests(experiment_counts).

:- begin_tests(experiment_success).

test(whole_experiment_equals_brute) :-
    Options = [columns(3), max(4), width(2), planner(brute), jobs(2)],
    experiment_counts(Options, [], C1),
    experiment_counts(Options, [method(brute)], C2),
    assertion(C1 == C2).
test(jobs_do_not_change_results) :-
    experiment_counts([columns(2), max(6), width(2), planner(brute), jobs(1)], [], C1),
    experiment_counts([columns(2), max(6), width(2), planner(brute), jobs(2)], [], C2),
    assertion(C1 == C2).
test(pairs_and_plans) :-
    experiment_setting([columns(2), max(4), width(2), planner(brute)], S),
    success_experiment(S, [], R),
    assertion(R.pairs =:= 25 * 9),
    assertion(R.plans =:= 81),
    assertion(R.all =< R.bound),
    forall(member(F, R.columns), assertion(R.all =< F)).
%   The bound by brute force: every initial configuration and goal.
test(bound_brute_force) :-
    experiment_setting([columns(2), max(4), width(2), planner(brute)], S),
    success_experiment(S, [], R),
    Scale = S.scale,
    setting_goals(S, Gs),
    aggregate_all(count,
                  ( between(0, 4, A), between(0, 4, B),
                    member(G, Gs),
                    quality_box(Scale, G, Box),
                    foldl([L-H, L0-H0, L1-H1]>>(L1 is L0+L, H1 is H0+H), Box, 0-0, Lo-Hi),
                    T is A + B, T >= Lo, T =< Hi
                  ),
                  N),
    assertion(R.counts.bound =:= N).
%   The per-pair simulation (as the online planner does) on every true
%   configuration agrees with the factored experiment.
test(all_achieved_by_simulation) :-
    experiment_setting([columns(2), max(4), width(2), planner(brute)], S),
    success_experiment(S, [], R),
    Scale = S.scale,
    setting_planner(S, P),
    setting_goals(S, Gs),
    aggregate_all(count,
                  ( between(0, 4, A), between(0, 4, B),
                    observe_counts(Scale, [A, B], O),
                    member(G, Gs),
                    planner_plan(P, O, G, Plan, _),
                    execute_plan([A, B], Plan, Final, _),
                    columns_achieved(Scale, Final, G, Bs),
                    \+ memberchk(false, Bs)
                  ),
                  N),
    assertion(R.counts.all =:= N).
test(sampled_goals_are_seeded) :-
    experiment_setting([columns(2), max(4), width(2), goals(5), seed(3)], S),
    setting_goals(S, G1),
    setting_goals(S, G2),
    assertion(G1 == G2),
    length(G1, 5).
test(sampled_goals_experiment) :-
    experiment_setting([columns(2), max(4), width(2), goals(4), planner(brute)], S),
    success_experiment(S, [], R),
    assertion(R.pairs =:= 25 * 4).
test(robust_model) :-
    experiment_setting([columns(2), max(4), width(2), model(interval)], S),
    success_experiment(S, [], R),
    assertion(R.planner_used == robust),
    assertion(R.all =< R.bound).
test(robust_guaranteed_is_achieved) :-
    % a guaranteed plan (interval model: believed reached) always succeeds.
    experiment_setting([columns(2), max(4), width(2), model(interval)], S),
    success_experiment(S, [], R),
    assertion(R.counts.reached =< R.counts.all).
test(granularity) :-
    granularity_experiment([columns(2), max(4), planner(brute)], [1, 2, 4], [], Rs),
    findall(W, (member(R, Rs), get_dict(setting, R, S), get_dict(width, S, W)), Ws),
    assertion(Ws == [1, 2, 4]),
    forall(member(R, Rs),
           ( K is 4 // R.setting.width + 1,
             assertion(R.pairs =:= 25 * K^2)
           )).

:- end_tests(experiment_success).

:- begin_tests(experiment_setting).

bad(Options, What) :-
    catch(experiment_setting(Options, _), error(qgolog(bad_setting(W, _)), _), true),
    W = What0,
    (   What0 = width_max(_, _) -> What = width_max ; What = What0 ).

test(paper_scale) :-
    experiment_setting([], S),
    paper_scale(P),
    assertion(S.scale.qualities == P.qualities),
    assertion(S.planner == optimal).
test(width_not_dividing, [W == width_max]) :-
    bad([width(5)], W).
test(bad_values, [forall(member(O-W, [columns(0)-columns, max(0)-max, width(0)-width,
                                      jobs(0)-jobs, goals(x)-goals, goals('0')-goals,
                                      model(foo)-model, planner(foo)-planner,
                                      seed(a)-seed]))]) :-
    bad([O], W0),
    assertion(W0 == W).
test(model_planner) :-
    catch(experiment_setting([model(interval), planner(optimal)], _), E, true),
    assertion(E = error(qgolog(bad_setting(model_planner(interval), optimal)), _)).
test(messages_are_sentences) :-
    forall(member(O, [[width(5)], [planner(foo)], [goals(x)], [jobs(0)]]),
           ( catch(experiment_setting(O, _), E, true),
             message_text(E, Text),
             assertion(sub_string(Text, _, _, 0, "."))
           )).
test(too_many_plans) :-
    experiment_setting([width(1)], S),
    catch(success_experiment(S, [], _), E, true),
    assertion(E = error(qgolog(bad_setting(too_many_plans(_), _)), _)).

message_text(E, Text) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(Text0),
                   print_message_lines(current_output, '', Lines)),
    split_string(Text0, "", "\n ", [Text]).

:- end_tests(experiment_setting).

:- begin_tests(experiment_report).

small_result(R) :-
    experiment_setting([columns(2), max(4), width(2), planner(brute)], S),
    success_experiment(S, [], R).

test(text) :-
    small_result(R),
    with_output_to(string(T), success_report(text, R, current_output)),
    assertion(sub_string(T, _, _, _, "All columns achieved")),
    assertion(sub_string(T, _, _, _, "19/75")).
test(json) :-
    small_result(R),
    with_output_to(string(T), success_report(json, R, current_output)),
    atom_json_dict(T, D, []),
    assertion(D.all.exact == "19/75"),
    assertion(abs(D.all.value - 19/75) < 1.0e-9),
    assertion(D.pairs =:= 225).
test(csv) :-
    small_result(R),
    with_output_to(string(T), success_report(csv, R, current_output)),
    split_string(T, "\n", "", [Header, Row, ""]),
    split_string(Header, ",", "", Hs),
    split_string(Row, ",", "", Vs),
    length(Hs, N),
    assertion(length(Vs, N)).
test(success_svg_well_formed) :-
    small_result(R),
    svg_well_formed(success_svg(R)).
test(granularity_svg_well_formed) :-
    granularity_experiment([columns(2), max(4), planner(brute)], [1, 2, 4], [], Rs),
    svg_well_formed(granularity_svg(Rs)),
    with_output_to(string(T), granularity_report(text, Rs, current_output)),
    assertion(sub_string(T, _, _, _, "Width")).
test(exact_text) :-
    exact_text(3r4, T),
    assertion(T == '3/4'),
    exact_text(2, T2),
    assertion(T2 == '2').

svg_well_formed(Writer) :-
    tmp_file_stream(text, File, Out0),
    close(Out0),
    setup_call_cleanup(open(File, write, Out, [encoding(utf8)]),
                       call(Writer, Out),
                       close(Out)),
    load_structure(File, DOM, [dialect(xml), space(remove)]),
    delete_file(File),
    assertion(DOM = [element(svg, _, _)]).

:- end_tests(experiment_report).
