:- module(test_graded, []).

/*  Graded declarations (qgolog_qbelief_graded, docs/GRADED.md): the
    generated laws of domains/moving_blocks_graded.pl against the
    hand-written ones of domains/moving_blocks.pl on seeded random move
    sequences; another scale (scales/width3.json) against the reference
    model qgolog_qbelief_paper; two quantities of different scales in one
    domain; the bad inputs through bin/qgolog run.  */

:- use_module(library(plunit)).
:- use_module(bin_support).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/qbelief/graded)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/cli/qgolog)).

qgolog_file(Rel, File) :-
    absolute_file_name(qgolog(Rel), File, [access(read)]).

:- meta_predicate with_domain(+, -, 0), with_text_domain(+, -, 0).

with_domain(Rel, D, Goal) :-
    qgolog_file(Rel, File),
    setup_call_cleanup(domain_load(File, D), Goal, domain_unload(D)).

%   A temporary domain file holding Text.
with_text_domain(Text, D, Goal) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S),
    setup_call_cleanup(domain_load(File, D), Goal,
                       ( domain_unload(D), delete_file(File) )).

%   Every belief fluent of the hand-written state H equals the generated
%   one of G, for the five columns.
same_beliefs(H, G) :-
    forall(between(1, 5, C),
           ( forall(member(Q, [zero, small, medium, large]),
                    ( HF =.. [Q, C],
                      state_value(H, HF, HV),
                      state_value(G, degree(height(C), Q), GV),
                      assertion(HV =:= GV) )),
             state_value(H, believe(C), HB),
             state_value(G, belief(height(C)), GB),
             assertion(HB == GB) )).

possible_moves(D, S, Moves) :-
    findall(move(X,Y), action_possible(D, move(X,Y), S), Moves).

random_walk(_, _, _, _, 0) :- !.
random_walk(DH, DG, SH0, SG0, N) :-
    possible_moves(DH, SH0, MH),
    possible_moves(DG, SG0, MG),
    assertion(MH == MG),
    random_member(A, MH),
    state_after(DH, A, SH0, SH),
    state_after(DG, A, SG0, SG),
    same_beliefs(SH, SG),
    N1 is N - 1,
    random_walk(DH, DG, SH, SG, N1).

:- begin_tests(graded).

test(table3_initial_beliefs_equal) :-
    with_domain('domains/moving_blocks.pl', DH,
      with_domain('domains/moving_blocks_graded.pl', DG,
        ( initial_state(DH, SH), initial_state(DG, SG),
          same_beliefs(SH, SG) ))).

test(random_sequences_equal_handwritten) :-
    with_domain('domains/moving_blocks.pl', DH,
      with_domain('domains/moving_blocks_graded.pl', DG,
        ( initial_state(DH, SH), initial_state(DG, SG),
          forall(between(1, 12, Seed),
                 ( set_random(seed(Seed)),
                   random_walk(DH, DG, SH, SG, 25) )) ))).

%   Putting on column 4, believed large, saturates: nothing changes.
test(saturation_at_top) :-
    with_domain('domains/moving_blocks_graded.pl', D,
      ( initial_state(D, S0),
        state_after(D, move(1,4), S0, S1),
        state_value(S1, degree(height(4), large), 1),
        state_value(S1, belief(height(4)), large) )).

%   Two takes from column 1 (medium, p = 8) give 0.5 / 0.5: the main
%   belief stays medium (tie rule); the third makes it small.
test(tie_keeps_previous_belief) :-
    with_domain('domains/moving_blocks_graded.pl', D,
      ( initial_state(D, S0),
        state_after(D, move(1,3), S0, S1),
        state_after(D, move(1,3), S1, S2),
        state_value(S2, degree(height(1), medium), M2),
        state_value(S2, degree(height(1), small), Sm2),
        state_value(S2, belief(height(1)), B2),
        state_after(D, move(1,3), S2, S3),
        state_value(S3, belief(height(1)), B3),
        assertion(M2 =:= 1r2), assertion(Sm2 =:= 1r2),
        assertion(B2 == medium), assertion(B3 == small) )).

test(run_prints_table3_plan) :-
    qgolog_file('domains/moving_blocks_graded.pl', File),
    bin_run([run, File], Out, _, Status),
    assertion(Status == 0),
    assertion(Out == "move(1,2)\nmove(1,3)\nmove(1,3)\nmove(4,3)\nmove(4,3)\nmove(4,3)\nmove(5,3)\nmove(5,3)\nmove(5,3)\n").

%   width3 (G = 3) with effects -1, +1 and +2: the degrees equal the
%   reference model's after every action, the main belief too for the
%   unit effects.
width3_text(Text) :-
    qgolog_file('scales/width3.json', Scale),
    format(string(Text),
"c(1).
prim_action(take(C)) :- c(C).
prim_action(put(C)) :- c(C).
prim_action(put2(C)) :- c(C).
poss(take(C), neg(believed(q(C), zero))).
poss(put(_), true).
poss(put2(_), true).
graded(q(C), scale(file('~w'))) :- c(C).
graded_effect(take(C), q(C), -1).
graded_effect(put(C), q(C), 1).
graded_effect(put2(C), q(C), 2).
graded_initially(q(1), small).
", [Scale]).

reference_after(Scale, take(_), B0, B) :- belief_after_take(Scale, B0, B).
reference_after(Scale, put(_), B0, B) :- belief_after_put(Scale, B0, B).
reference_after(Scale, put2(_), B0, B) :-
    belief_after_put(Scale, B0, B1),
    belief_after_put(Scale, B1, B).

width3_walk(_, _, _, _, 0) :- !.
width3_walk(D, Scale, S0, B0, N) :-
    findall(A, action_possible(D, A, S0), As),
    random_member(A, As),
    state_after(D, A, S0, S),
    reference_after(Scale, A, B0, B),
    belief_degrees(Scale, B, Pairs),
    forall(member(Q-RD, Pairs),
           ( state_value(S, degree(q(1), Q), GD),
             assertion(GD =:= RD) )),
    (   A = put2(_)
    ->  true
    ;   belief_main(B, Main),
        state_value(S, belief(q(1)), GM),
        assertion(GM == Main)
    ),
    N1 is N - 1,
    width3_walk(D, Scale, S, B, N1).

test(width3_scale_matches_reference_model) :-
    qgolog_file('scales/width3.json', SF),
    scale_from_file(SF, Scale),
    width3_text(Text),
    with_text_domain(Text, D,
      ( initial_state(D, S0),
        observed_belief(Scale, small, B0),
        forall(between(1, 10, Seed),
               ( set_random(seed(Seed)),
                 width3_walk(D, Scale, S0, B0, 20) )) )).

%   Two quantities of different scales in one domain, a conditional
%   effect, and a goal over both reached by shortest/2 with the bound.
tank_text(
"tank(t).
prim_action(heat(T)) :- tank(T).
prim_action(fill(T)) :- tank(T).
prim_action(drain(T)) :- tank(T).
poss(heat(_), true).
poss(fill(_), true).
poss(drain(T), neg(believed(level(T), empty))).
graded(level(T), scale(paper_like)) :- tank(T).
graded(temp(T), scale([q(cold,0,0), q(warm,1,2), q(hot,3,4)])) :- tank(T).
graded_effect(heat(T), temp(T), +1).
graded_effect(fill(T), level(T), 2).
graded_effect(fill(T), temp(T), -1, neg(believed(temp(T), cold))).
graded_effect(drain(T), level(T), -1).
graded_initially(level(t), empty).
graded_initially(temp(t), cold).
graded_goal(level(t), full).
graded_goal(temp(t), hot).
proc(main, shortest([star(pi(A, A)), ?(graded_goals)], N^graded_steps_needed(N))).
").

tank_domain_text(Text) :-
    tank_text(T0),
    qgolog_file('scales/paper.json', _),
    atomic_list_concat(Parts, 'scale(paper_like)', T0),
    atomic_list_concat(Parts,
        'scale([q(empty,0,0), q(low,1,4), q(half,5,8), q(full,9,12)])', Text).

values(S, H, Names, Ds, B) :-
    maplist(degree_value(S, H), Names, Ds),
    state_value(S, belief(H), B).

degree_value(S, H, Q, V) :-
    state_value(S, degree(H, Q), V).

test(two_quantities_two_scales) :-
    tank_domain_text(Text),
    with_text_domain(Text, D,
      ( initial_state(D, S0),
        state_after(D, heat(t), S0, S1),       % temp p 0 -> 1: tie, stays cold
        values(S1, temp(t), [cold, warm, hot], T1, TB1),
        state_after(D, heat(t), S1, S2),       % p 2: warm
        values(S2, temp(t), [cold, warm, hot], T2, TB2),
        state_after(D, fill(t), S2, S3),       % level p 0 -> 2; temp p 2 -> 1
        values(S3, level(t), [empty, low, half, full], L3, LB3),
        values(S3, temp(t), [cold, warm, hot], T3, TB3),
        state_after(D, fill(t), S3, S4),       % level p 4: low; temp p 1 -> 0
        values(S4, level(t), [empty, low, half, full], L4, LB4),
        values(S4, temp(t), [cold, warm, hot], T4, TB4),
        state_after(D, fill(t), S4, S5),       % temp cold: the -1 does not apply
        values(S5, temp(t), [cold, warm, hot], T5, _)
      )),
    assertion(T1 == [1r2, 1r2, 0]), assertion(TB1 == cold),
    assertion(T2 == [0, 1, 0]), assertion(TB2 == warm),
    assertion(L3 == [1r2, 1r2, 0, 0]), assertion(LB3 == empty),
    assertion(T3 == [1r2, 1r2, 0]), assertion(TB3 == warm),
    assertion(L4 == [0, 1, 0, 0]), assertion(LB4 == low),
    assertion(T4 == [1, 0, 0]), assertion(TB4 == cold),
    assertion(T5 == [1, 0, 0]).

%   level full needs p >= 11 (6 fills of +2, saturating at 12); temp hot
%   needs p = 4 (G = 2, 4 heats); fills cool it only when not believed cold.
test(two_quantities_shortest_plan) :-
    tank_domain_text(Text),
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S),
    bin_run([run, File], Out, Err, Status),
    delete_file(File),
    assertion(Status == 0),
    assertion(Err == ""),
    split_string(Out, "\n", "", Lines0),
    exclude(==(""), Lines0, Lines),
    msort(Lines, Sorted),
    assertion(Sorted == ["fill(t)", "fill(t)", "fill(t)", "fill(t)",
                         "fill(t)", "fill(t)",
                         "heat(t)", "heat(t)", "heat(t)", "heat(t)"]).

bad_run(Text, Err, Status) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S),
    bin_run([run, File], _, Err0, Status),
    delete_file(File),
    file_base_name(File, Base),
    atomic_list_concat(Parts, Base, Err0),
    atomic_list_concat(Parts, 'F', Err1),
    atom_string(Err1, Err).

head_text("col(1).\nprim_action(a(C)) :- col(C).\nposs(a(_), true).\n").

test(bad_scale_gap) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale([q(zero,0,0), q(small,2,3)])) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:4: Bad scale inline: the interval of small starts at 2, expected 1")),
    split_string(Err, "\n", "", Ls), exclude(==(""), Ls, [_]).

test(bad_scale_overlap) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale([q(zero,0,0), q(small,1,3), q(big,3,5)])) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:4: Bad scale inline: the interval of big starts at 3, expected 4")).

test(bad_scale_no_zero_for_paper_model) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale([q(low,0,1), q(high,2,3)])) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:4: Scale inline does not fit the paper model: its first quality must be exactly {0}.")).

test(bad_scale_unequal_widths) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale([q(zero,0,0), q(s,1,2), q(l,3,5)])) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:4: Scale inline does not fit the paper model: its qualities above zero must have equal widths.")).

test(effect_on_undeclared_quantity) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale(paper)) :- col(C).\ngraded_effect(a(C), w(C), 1).\nproc(main, a(1)).\n", T),
    bad_run(T, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:5: w(_) is not a declared graded quantity")).

test(goal_unknown_quality) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale(paper)) :- col(C).\ngraded_initially(h(1), zero).\ngraded_goal(h(1), huge).\nproc(main, a(1)).\n", T),
    bad_run(T, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:6: h(1) names the quality huge, which the scale of h(1) does not have (it has: zero, small, medium, large).")).

test(condition_unknown_quality) :-
    string_concat("col(1).\nprim_action(a(C)) :- col(C).\ngraded(h(C), scale(paper)) :- col(C).\n",
                  "poss(a(C), believed(h(C), smal)).\nproc(main, a(1)).\n", T),
    bad_run(T, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:4: h(_) names the quality smal")).

test(effect_size_not_integer) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale(paper)) :- col(C).\ngraded_effect(a(C), h(C), 0.5).\nproc(main, a(1)).\n", T),
    bad_run(T, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:5: the effect size 0.5 of a graded_effect must be an integer.")).

test(bad_scale_spec) :-
    head_text(H),
    string_concat(H, "graded(h(C), scale(file(3))) :- col(C).\nproc(main, a(1)).\n", T),
    bad_run(T, Err, Status),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "F:4: scale(file(3)) is no scale: write scale(paper), scale(file(Path)) or scale([q(Name, Min, Max), ...]).")).

:- end_tests(graded).
