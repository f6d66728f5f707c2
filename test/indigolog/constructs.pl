/*  constructs.pl - one procedure per program construct, on a counter.

    Written for QGolog's IndiGolog test vectors; IndiGolog syntax in the
    dialect both interpreters read (prim_fluent/initially/causes_val).
    Each proc p(Construct) exercises one construct; test/indigolog/vectors.pl
    says which are run under which interpreter (the vanilla interpreter
    knows only sequences, ?, ndet, pi, star, if, while, conc, pconc, iconc,
    search and the interrupts).

    Exercises besides the constructs: prim_action with an unbound argument
    (say(_), instantiated when a program names it; written with write/1, so
    say('hello world') prints `say(hello world)`), pi with a Prolog variable,
    an atom variable, a list of atom variables, and an atom variable that
    must NOT be replaced inside a procedure's body (IndiGolog substitutes
    in the program term only), sorts, rule/3 for achieve/1.
*/

execute(Action, Outcome) :- ask_execute(Action, Outcome).
exog_occurs(_) :- fail.

prim_action(say(_)).
prim_action(inc).
prim_action(dec).
prim_action(a).
prim_action(b).
prim_action(c).

prim_fluent(count).
prim_fluent(mode).

initially(count, 0).
initially(mode, idle).

causes_val(inc, count, N, N is count + 1).
causes_val(dec, count, N, N is count - 1).
causes_val(a, mode, busy, true).
causes_val(b, mode, idle, true).

poss(say(_), true).
poss(inc, true).
poss(dec, count > 0).
poss(a, true).
poss(b, true).
poss(c, mode = busy).

% a sort, as eval_bat reads them
colour([red, green, blue]).

% --- sequences ---------------------------------------------------------
proc(p(seq), [a, [c, b], say('hello world')]).
proc(p(seq_improper), [a | tail]).
proc(tail, [c, say(tail)]).
proc(p(seq_empty), []).

% --- tests: a test is a transition of its own ---------------------------
proc(p(test), [inc, ?(count = 1), say(one)]).
proc(p(test_fails), [inc, ?(count = 2), say(two)]).

% --- nondeterministic choice: online, no backtracking over what was done
proc(p(ndet), ndet([dec, say(first)], [inc, say(second)])).
proc(p(ndet_commits), [ndet([inc, ?(count = 5)], [inc, inc]), say(end)]).

% --- pi -------------------------------------------------------------------
proc(p(pi_var), pi(X, [?(X = 3), say(X)])).
proc(p(pi_atom), [inc, pi(n, [?(n is count + 2), say(n)])]).
proc(p(pi_atom_not_in_procs), pi(n, [?(n = 7), shout])).
proc(shout, say(n)).
proc(p(pi_list), pi([x, y], [?(x = 1), ?(y is x + 1), say(x - y)])).
proc(p(pi_sort), pi(k, colour, [?(k = green), say(k)])).

% --- star: the main interpreter skips a final prefix, the vanilla one steps
proc(p(star), [inc, inc, star(dec), say(done)]).
proc(p(star_search), search([star(inc), ?(count = 2), say(two)])).

% --- if, while, for --------------------------------------------------------
proc(p(if), [if(count = 0, say(zero), say(nonzero)), inc,
             if(count = 0, say(zero), say(nonzero))]).
proc(p(while), [while(count < 3, inc), say(done)]).
proc(p(for), for(x, [1, 2, 3], say(x))).
proc(p(for_sort), for(k, colour, say(k))).

% --- concurrency ----------------------------------------------------------
proc(p(conc), conc([?(mode = busy), say(left)], [a, say(right)])).
proc(p(pconc), pconc([?(count > 0), say(high)], [inc, say(low), inc])).
proc(p(iconc), [inc, inc, iconc(dec), ?(count = 0), say(done)]).
proc(p(rconc), rconc([a, ?(mode = idle), say(l)], [?(mode = busy), b])).
proc(p(rconc_list), rconc([[say(only), inc]])).
proc(p(rrobin), rrobin([[say(a1), say(a2)], [say(b1), say(b2)]])).
proc(p(atomic), [atomic([say(x), say(y)]), say(z)]).

% --- choice variants --------------------------------------------------------
proc(p(wndet), wndet([dec, say(a)], say(b))).
proc(p(wndet_search), search([wndet(inc, [inc, inc]), ?(count = 2), say(two)])).
proc(p(ndet_search), search([ndet(inc, [inc, inc]), ?(count = 2), say(two)])).
proc(p(rndet), rndet([dec, say(a)], say(b))).
proc(p(rpi), rpi(x, [1, 2, 3], [?(x = 2), say(x)])).
proc(p(rpi_sort), rpi((k, colour), [?(k = blue), say(k)])).

% --- guarded execution, goals -----------------------------------------------
proc(p(gexec), [gexec(count < 2, [inc, inc, inc]), say(done)]).
rule(reach(N), count < N, [inc, achieve(reach(N))]).
rule(reach(N), count >= N, []).
proc(p(achieve), [achieve(reach(2)), say(reached)]).

% --- search and its marks ---------------------------------------------------
proc(p(search), search([ndet(dec, inc), ndet(dec, inc), ?(count = 0), say(back)])).
proc(p(search_first), search([ndet([a, a, inc], inc), ?(count > 0), say(found)])).   % depth-first, not shortest
proc(p(search_message), search([inc, say(x)], "counting")).
proc(p(search_message_empty), [search([], "nothing"), say(after)]).
proc(p(commit), search([ndet(inc, [inc, inc]), commit, ?(count = 2), say(two)])).
proc(p(no_commit), search([ndet(inc, [inc, inc]), ?(count = 2), say(two)])).
proc(p(searchc), searchc([inc, ndet(dec, say(kept))])).
proc(p(wait), [say(a), wait, say(b)]).
proc(p(abort), [say(a), abort, say(b)]).

% --- conditions ---------------------------------------------------------------
proc(p(some_atom), [inc, if(some(n, and(n is count * 10, n > 5)), say(yes), say(no))]).
proc(p(all_atom), if(all(n, neg(n = count)), say(yes), say(no))).
proc(p(or_and_lists), [if(or([count = 5, mode = idle]), say(or), say(not_or)),
                       if(and([count = 0, mode = idle, true]), say(and), say(not_and))]).
proc(p(impl), [if(impl(count > 0, mode = busy), say(holds), say(fails)), inc,
               if(impl(count > 0, mode = busy), say(holds), say(fails))]).
proc(p(neg_proc), if(neg(is_zero), say(nonzero), say(zero))).
proc(is_zero, count = 0).

% --- fluents inside an action's arguments (the main interpreter evaluates them)
proc(p(fluent_arg), [inc, say(count)]).

% --- abort: abort/0 ends the run, abort(P) makes the process flag P false
prim_fluent(running).
initially(running, true).
proc(p(abort), [say(a), abort, say(b)]).
proc(p(abort_process), [abort(running), if(running = false, say(stopped), say(going))]).
