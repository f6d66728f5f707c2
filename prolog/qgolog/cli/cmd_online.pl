:- module(qgolog_cli_online,
          [ cmd_online/1                % +Argv
          ]).

/** <module> qgolog online: act, sense and replan against a world or a device

    qgolog online --initial 5,3,0,7,10 --goal L,Z,S,S,L
    qgolog online --initial 5,3,0,7,10 --goal L,Z,S,S,L --noise 0.1 --seed 7 --model probability
    qgolog online --scenario s.json --device 'python3 examples/device_sim.py --initial 5,3,0,7,10'
    qgolog online --domain domains/tank.pl --proc control --true 'level(tank)=2,temp(tank)=0' --seed 3
    qgolog online --domain domains/tank.pl --proc control --model probability

Exit status: 0 when the goal is reached (the robot is certain), 1 when
the run stops otherwise (unreachable, step bound, uncertain), 2 for bad
flags or a device fault (the run up to the fault is printed first).
*/

:- use_module(library(main)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(option)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/blocks/scenario)).
:- use_module(library(qgolog/blocks/online)).
:- use_module(library(qgolog/qbelief/graded_sim)).
:- use_module(library(qgolog/cli/qgolog)).
:- use_module(library(qgolog/cli/scenario_flags)).

opt_type(initial,        initial,        atom).
opt_type(goal,           goal,           atom).
opt_type(goal_counts,    goal_counts,    atom).
opt_type(scenario,       scenario,       file(read)).
opt_type(scale,          scale,          file(read)).
opt_type(noise,          noise,          number).
opt_type(seed,           seed,           integer).
opt_type(model,          model,          atom).
opt_type(max_steps,      max_steps,      nonneg).
opt_type(observe_cost,   observe_cost,   number).
opt_type(confidence,     confidence,     number).
opt_type(format,         format,         oneof([text, json])).
opt_type(device,         device,         atom).
opt_type(device_timeout, device_timeout, number).
opt_type(domain,         domain,         file(read)).
opt_type(proc,           proc,           atom).
opt_type(true,           true,           atom).
opt_type(slip,           slip,           number).

opt_help(help(usage), " online [--initial C1,..] --goal Q1,.. [--scenario FILE] [--device CMD] [options]").
opt_help(initial,        "True initial counts of the simulated world, e.g. 5,3,0,7,10").
opt_help(goal,           "Goal qualities (full names or first letters), e.g. L,Z,S,S,L").
opt_help(goal_counts,  "A goal configuration of counts the robot observes").
opt_help(scenario,       "A scenario JSON file (flags given as well override it)").
opt_help(scale,          "A scale JSON file (default: the paper's zero/small/medium/large)").
opt_help(noise,          "Observation noise E, 0 =< E < 0.5: at an interval border the neighbouring quality is seen with probability E (default 0)").
opt_help(seed,           "Random seed of the simulated world's noisy sensor (default 1)").
opt_help(model,          "Belief model: interval or probability (default: probability when --noise > 0, else interval); with --domain: paper, interval or probability (overrides the domain's graded_model/1)").
opt_help(confidence,     "Stop at the goal when every column is in its goal quality with at least this probability (default 0.99)").
opt_help(max_steps,    "Most actions (moves and observations) to do (default 100)").
opt_help(observe_cost, "Cost of one observation, in probability of success (default 0.05)").
opt_help(format,         "Output format: text (default) or json").
opt_help(device,         "A device program to act on instead of the simulated world; split into words, no shell").
opt_help(device_timeout, "Seconds to wait for each device answer (default 5)").
opt_help(domain,         "Run a procedure of this graded domain file online against its simulated world (e.g. domains/approach.pl)").
opt_help(proc,           "With --domain: the procedure to run (default main)").
opt_help(true,           "With --domain: true initial counts of graded quantities, e.g. 'distance(cup)=6' (others are drawn within their initial quality)").
opt_help(slip,           "With --domain: probability that an action with graded effects slips and changes nothing (default 0)").

%!  cmd_online(+Argv:list(atom)) is det.
%
%   @throws qgolog_exit(1) when the run ends without reaching the goal,
%   qgolog_exit(2) on a device fault; error terms for bad flags.

cmd_online(Argv) :-
    argv_options(Argv, Positional, Options, []),
    (   Positional == []
    ->  true
    ;   format(string(Msg), "online takes no positional arguments (got ~w).", [Positional]),
        cli_fail(Msg)
    ),
    option(format(Format), Options, text),
    (   domain_run(Options, File, Proc, DOptions)
    ->  graded_online(File, Proc, DOptions, Result),
        print_domain_result(Format, Result),
        domain_exit_status(Result.stopped, Status)
    ;   request_from_options(Options, Request),
        online_solve(Request, Result),
        print_result(Format, Result),
        exit_status(Result.stopped, Status)
    ),
    (   Status =:= 0
    ->  true
    ;   throw(qgolog_exit(Status))
    ).

domain_exit_status("final", 0) :- !.
domain_exit_status(_, 1).

%   domain_run(+Options, -File, -Proc, -DomainOptions): a --domain run,
%   or a --scenario file with a "domain" entry (scenarios/approach.json).
domain_run(Options, File, Proc, DOptions) :-
    (   option(domain(File0), Options)
    ->  Base = _{}
    ;   option(scenario(SFile), Options),
        json_file_dict(SFile, scenario, Base),
        is_dict(Base),
        get_dict(domain, Base, File1)
    ->  forall(get_dict(K, Base, _), domain_key(K, SFile)),
        file_directory_name(SFile, Dir),
        directory_file_path(Dir, '..', Top),
        (   exists_file(File1)
        ->  File0 = File1
        ;   directory_file_path(Top, File1, File0)
        )
    ),
    File = File0,
    dict_default(proc, Base, main, Proc0),
    option(proc(ProcText), Options, Proc0),
    (   atom(ProcText), catch(term_to_atom(Proc, ProcText), _, fail), callable(Proc)
    ->  true
    ;   Proc = ProcText
    ),
    findall(O, domain_option(Options, Base, O), DOptions0),
    (   option(true(Text), Options)
    ->  true_values(Text, '--true', Given)
    ;   get_dict(true, Base, Spec)
    ->  true_values(Spec, 'the scenario\'s "true"', Given)
    ;   Given = []
    ),
    DOptions = [true(Given)|DOptions0].

domain_key(K, File) :-
    (   memberchk(K, [domain, proc, true, slip, noise, seed, max_steps, model, name, description])
    ->  true
    ;   format(string(Msg), "Scenario ~w: unknown key \"~w\" for a domain run.", [File, K]),
        cli_fail(Msg)
    ).

domain_option(Options, Base, O) :-
    member(K, [slip, noise, seed, max_steps, model]),
    Flag =.. [K, V0],
    (   option(Flag, Options)
    ->  true
    ;   get_dict(K, Base, V0)
    ),
    (   K == model, string(V0)
    ->  atom_string(V, V0)
    ;   V = V0
    ),
    O =.. [K, V].

%   true_values(+Spec, +Where, -Pairs): 'distance(cup)=6,level(tank)=2'
%   (a flag or a scenario string) or a JSON object {"distance(cup)": 6},
%   read as data (read_term, nothing is called).
true_values(Spec, Where, Pairs) :-
    (   is_dict(Spec)
    ->  dict_pairs(Spec, _, KVs),
        maplist(key_value_text, KVs, Parts),
        atomic_list_concat(Parts, ',', Text)
    ;   Text = Spec
    ),
    (   ( atom(Text) ; string(Text) ),
        catch(term_string(T, Text, [variable_names(Vs)]), _, fail),
        Vs == [],
        conj_list(T, Eqs),
        maplist(eq_pair, Eqs, Pairs)
    ->  true
    ;   format(string(Msg), "Bad true values ~w in ~w: write Quantity=Count,... e.g. 'distance(cup)=6'.", [Text, Where]),
        cli_fail(Msg)
    ).

key_value_text(K-V, T) :-
    format(atom(T), "~w=~q", [K, V]).

conj_list((A, B), [A|Bs]) :-
    !,
    conj_list(B, Bs).
conj_list(A, [A]).

eq_pair(H=N, H-N) :-
    callable(H).

print_domain_result(json, Result) :-
    json_write_dict(current_output, Result, [width(0)]),
    nl.
print_domain_result(text, Result) :-
    maplist(event_row, Result.events, Rows),
    column_stops([row(step, action, result, truth, 'belief after')|Rows], Stops),
    forall(member(Row, [row(step, action, result, truth, 'belief after')|Rows]),
           print_row(Stops, Row)),
    object_text(Result.truth, Truth),
    object_text(Result.fluents, Fluents),
    atomic_list_concat([Truth, Fluents], ' ', AtEnd0),
    normalize_space(atom(AtEnd), AtEnd0),
    format("Stopped: ~w~nTrue at the end: ~w~n", [Result.stopped, AtEnd]),
    format("Steps: ~w (failed: ~w, slipped: ~w)~n",
           [Result.steps, Result.failed, Result.slipped]).

event_row(E, row(Step, Action, Res, TT, BT)) :-
    get_dict(step, E, Step),
    get_dict(action, E, Action),
    get_dict(result, E, Res),
    object_text(E.truth, TT),
    beliefs_text(E.beliefs, E.fluents, BT).

%   The columns start where the widest entry of the column before ends,
%   plus two blanks.
column_stops(Rows, [C1, C2, C3, C4]) :-
    maplist(column_widths, Rows, Widths),
    foldl(max_widths, Widths, [0, 0, 0, 0], [W1, W2, W3, W4]),
    C1 is W1 + 2,
    C2 is C1 + W2 + 2,
    C3 is C2 + W3 + 2,
    C4 is C3 + W4 + 2.

column_widths(row(A, B, C, D, _), Ws) :-
    maplist([X, W]>>( format(string(S), "~w", [X]), string_length(S, W) ),
            [A, B, C, D], Ws).

max_widths(Ws, Ms0, Ms) :-
    maplist([W, M0, M]>>(M is max(W, M0)), Ws, Ms0, Ms).

print_row([C1, C2, C3, C4], row(A, B, C, D, E)) :-
    format("~w~t~*|~w~t~*|~w~t~*|~w~t~*|~w~n", [A, C1, B, C2, C, C3, D, C4, E]).

object_text(Dict, Text) :-
    dict_pairs(Dict, _, Pairs),
    maplist(pair_text, Pairs, Parts),
    atomic_list_concat(Parts, ' ', Text).

%   distance(cup): near (near 0.75, touching 0.25); other fluents.
beliefs_text(Beliefs, Fluents, Text) :-
    dict_pairs(Beliefs, _, BPairs),
    maplist(quantity_belief_text, BPairs, BParts),
    dict_pairs(Fluents, _, FPairs),
    exclude(zero_value, FPairs, Shown),
    maplist(pair_text, Shown, FParts),
    append(BParts, FParts, Parts),
    atomic_list_concat(Parts, '; ', Text).

quantity_belief_text(H-B, Text) :-
    dict_pairs(B.degrees, _, DPairs),
    maplist(degree_part, DPairs, DParts),
    atomic_list_concat(DParts, ', ', DText),
    format(atom(Text), "~w: ~w (~w)", [H, B.belief, DText]).

degree_part(Q-D, T) :-
    (   integer(D)
    ->  format(atom(T), "~w ~w", [Q, D])
    ;   format(atom(T), "~w ~2f", [Q, D])
    ).

zero_value(_-V) :-
    number(V),
    V =:= 0.

pair_text(K-V, T) :-
    (   float(V)
    ->  format(atom(T), "~w=~2f", [K, V])
    ;   format(atom(T), "~w=~w", [K, V])
    ).

exit_status(goal, 0) :- !.
exit_status(device_fault, 2) :- !.
exit_status(_, 1).

request_from_options(Options, Request) :-
    (   option(scenario(File), Options)
    ->  scenario_file_dict(File, Base)
    ;   Base = _{}
    ),
    (   option(scale(ScaleFile), Options)
    ->  scale_from_file(ScaleFile, Scale0),
        B1 = Base.put(scale, Scale0)
    ;   B1 = Base
    ),
    scenario_flags(Options, [initial, goal, goal_counts, noise, seed, model], B1, B2),
    (   option(device(Command), Options)
    ->  Device = device(Command)
    ;   Device = none
    ),
    (   get_dict(initial, B2, _)
    ->  true
    ;   Device = device(_)
    ->  true
    ;   cli_fail("Give the initial counts with --initial C1,C2,... or a --scenario file (or a --device).")
    ),
    checked_request(B2, Device, R0),
    (   get_dict(model, B2, Model0)
    ->  model_atom(Model0, Model)
    ;   Model = default
    ),
    dict_default(noise, B2, 0, Noise0),
    noise_value(Noise0, _),
    dict_default(seed, B2, 1, Seed),
    (   integer(Seed)
    ->  true
    ;   format(string(SMsg), "Bad seed ~q: it must be an integer.", [Seed]),
        cli_fail(SMsg)
    ),
    option(max_steps(MaxSteps), Options, 100),
    option(observe_cost(Cost), Options, 0.05),
    (   Cost >= 0
    ->  true
    ;   format(string(CMsg), "Bad observation cost ~w: it must be at least 0.", [Cost]),
        cli_fail(CMsg)
    ),
    option(device_timeout(Timeout), Options, 5),
    (   Timeout > 0
    ->  true
    ;   format(string(TMsg), "Bad device timeout ~w: it must be a positive number of seconds.", [Timeout]),
        cli_fail(TMsg)
    ),
    option(confidence(Confidence), Options, 0.99),
    confidence_value(Confidence, _),
    R1 = R0.put(_{model:Model, noise:Noise0, seed:Seed, max_steps:MaxSteps,
                  observe_cost:Cost, confidence:Confidence}),
    (   Device = device(Cmd)
    ->  Request = R1.put(_{device:Cmd, device_timeout:Timeout})
    ;   Request = R1
    ).

dict_default(Key, Dict, Default, Value) :-
    (   get_dict(Key, Dict, V)
    ->  Value = V
    ;   Value = Default
    ).

model_atom(Model0, Model) :-
    (   atomic(Model0),
        atom_string(Model, Model0),
        memberchk(Model, [interval, probability])
    ->  true
    ;   format(string(Msg), "Unknown model ~w for online: use interval or probability.", [Model0]),
        cli_fail(Msg)
    ).

%   The scenario check (qgolog_blocks_scenario) wants initial counts; with a
%   device and none given, the goal alone is checked (the device holds
%   the truth).
checked_request(B, Device, Request) :-
    B1 = B.put(model, paper),
    (   get_dict(initial, B1, _)
    ->  scenario_from_json(B1, Request)
    ;   Device = device(_),
        (   get_dict(goal, B1, Goal)
        ->  is_list(Goal),
            length(Goal, N)
        ;   get_dict(goal_counts, B1, GC),
            is_list(GC),
            length(GC, N)
        )
    ->  length(Zeros, N),
        maplist(=(0), Zeros),
        scenario_from_json(B1.put(initial, Zeros), Request0),
        del_dict(initial, Request0, _, Request)
    ;   cli_fail("Give the goal with --goal Q1,Q2,... or a --scenario file.")
    ).

                 /*******************************
                 *            OUTPUT            *
                 *******************************/

print_result(json, Result) :-
    json_write_dict(current_output, Result, [width(0)]),
    nl.
print_result(text, Result) :-
    atomic_list_concat(Result.goal, ' ', GoalText),
    format("Online run (~w model, noise ~w); goal: ~w~n", [Result.model, Result.noise, GoalText]),
    format("~w~t~6|~w~t~20|~w~t~30|~w~n", [step, action, result, 'belief after (possible counts, main belief, degrees)']),
    forall(member(E, Result.events), print_event(E)),
    fault_suffix(Result, Suffix),
    format("Stopped: ~w~w~n", [Result.stopped, Suffix]),
    (   Result.final == null
    ->  format("Final true counts: unknown (the device did not tell them)~n", [])
    ;   atomic_list_concat(Result.final, ' ', FinalText),
        maplist(yes_no, Result.achieved, YN),
        atomic_list_concat(YN, ' ', AchText),
        format("Final true counts: ~w~nAchieved: ~w~n", [FinalText, AchText])
    ),
    format("Moves: ~w (failed: ~w), observations: ~w~n",
           [Result.moves, Result.failed, Result.observations]).

fault_suffix(Result, Text) :-
    (   get_dict(fault, Result, F)
    ->  format(string(Text), " (~w)", [F])
    ;   Text = ""
    ).

yes_no(true, yes).
yes_no(false, no).

print_event(E) :-
    (   E.action == move
    ->  format(atom(A), "move(~w,~w)", [E.from, E.to]),
        (   get_dict(ok, E, Ok)
        ->  ( Ok == true -> Res = ok ; Res = failed )
        ;   Res = fault
        )
    ;   format(atom(A), "observe(~w)", [E.column]),
        (   get_dict(seen, E, Seen)
        ->  Res = Seen
        ;   Res = fault
        )
    ),
    maplist(belief_text, E.belief, Texts),
    atomic_list_concat(Texts, ' | ', Line),
    format("~w~t~6|~w~t~20|~w~t~30|~w~n", [E.step, A, Res, Line]).

belief_text(null, '?') :-
    !.
belief_text(B, Text) :-
    (   B.low =:= B.high
    ->  format(atom(Range), "~w", [B.low])
    ;   format(atom(Range), "~w..~w", [B.low, B.high])
    ),
    dict_pairs(B.degrees, _, Pairs),
    (   Pairs = [_]
    ->  initial_upper(B.main, M),
        format(atom(Text), "~w ~w", [Range, M])
    ;   maplist(degree_text, Pairs, DTs),
        atomic_list_concat(DTs, ' ', DT),
        format(atom(Text), "~w ~w", [Range, DT])
    ).

degree_text(Q-D, T) :-
    initial_upper(Q, U),
    format(atom(T), "~w ~2f", [U, D]).

initial_upper(Q, U) :-
    sub_atom(Q, 0, 1, _, L),
    upcase_atom(L, U).
