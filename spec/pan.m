#define rand	pan_rand
#define pthread_equal(a,b)	((a)==(b))
#if defined(HAS_CODE) && defined(VERBOSE)
	#ifdef BFS_PAR
		bfs_printf("Pr: %d Tr: %d\n", II, t->forw);
	#else
		cpu_printf("Pr: %d Tr: %d\n", II, t->forw);
	#endif
#endif
	switch (t->forw) {
	default: Uerror("bad forward move");
	case 0:	/* if without executable clauses */
		continue;
	case 1: /* generic 'goto' or 'skip' */
		IfNotBlocked
		_m = 3; goto P999;
	case 2: /* generic 'else' */
		IfNotBlocked
		if (trpt->o_pm&1) continue;
		_m = 3; goto P999;

		 /* CLAIM answered_or_warned */
	case 3: // STATE 1 - _spin_nvr.tmp:3 - [((!(!(requested[1]))&&!((answered[1]||warned[1]))))] (0:0:0 - 1)
		
#if defined(VERI) && !defined(NP)
#if NCLAIMS>1
		{	static int reported1 = 0;
			if (verbose && !reported1)
			{	int nn = (int) ((Pclaim *)pptr(0))->_n;
				printf("depth %ld: Claim %s (%d), state %d (line %d)\n",
					depth, procname[spin_c_typ[nn]], nn, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported1 = 1;
				fflush(stdout);
		}	}
#else
		{	static int reported1 = 0;
			if (verbose && !reported1)
			{	printf("depth %d: Claim, state %d (line %d)\n",
					(int) depth, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported1 = 1;
				fflush(stdout);
		}	}
#endif
#endif
		reached[3][1] = 1;
		if (!(( !( !(((int)now.requested[1])))&& !((((int)now.answered[1])||((int)now.warned[1]))))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 4: // STATE 3 - _spin_nvr.tmp:4 - [((!(!(requested[0]))&&!((answered[0]||warned[0]))))] (0:0:0 - 1)
		
#if defined(VERI) && !defined(NP)
#if NCLAIMS>1
		{	static int reported3 = 0;
			if (verbose && !reported3)
			{	int nn = (int) ((Pclaim *)pptr(0))->_n;
				printf("depth %ld: Claim %s (%d), state %d (line %d)\n",
					depth, procname[spin_c_typ[nn]], nn, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported3 = 1;
				fflush(stdout);
		}	}
#else
		{	static int reported3 = 0;
			if (verbose && !reported3)
			{	printf("depth %d: Claim, state %d (line %d)\n",
					(int) depth, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported3 = 1;
				fflush(stdout);
		}	}
#endif
#endif
		reached[3][3] = 1;
		if (!(( !( !(((int)now.requested[0])))&& !((((int)now.answered[0])||((int)now.warned[0]))))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 5: // STATE 10 - _spin_nvr.tmp:9 - [(!((answered[1]||warned[1])))] (0:0:0 - 1)
		
#if defined(VERI) && !defined(NP)
#if NCLAIMS>1
		{	static int reported10 = 0;
			if (verbose && !reported10)
			{	int nn = (int) ((Pclaim *)pptr(0))->_n;
				printf("depth %ld: Claim %s (%d), state %d (line %d)\n",
					depth, procname[spin_c_typ[nn]], nn, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported10 = 1;
				fflush(stdout);
		}	}
#else
		{	static int reported10 = 0;
			if (verbose && !reported10)
			{	printf("depth %d: Claim, state %d (line %d)\n",
					(int) depth, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported10 = 1;
				fflush(stdout);
		}	}
#endif
#endif
		reached[3][10] = 1;
		if (!( !((((int)now.answered[1])||((int)now.warned[1])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 6: // STATE 15 - _spin_nvr.tmp:13 - [(!((answered[0]||warned[0])))] (0:0:0 - 1)
		
#if defined(VERI) && !defined(NP)
#if NCLAIMS>1
		{	static int reported15 = 0;
			if (verbose && !reported15)
			{	int nn = (int) ((Pclaim *)pptr(0))->_n;
				printf("depth %ld: Claim %s (%d), state %d (line %d)\n",
					depth, procname[spin_c_typ[nn]], nn, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported15 = 1;
				fflush(stdout);
		}	}
#else
		{	static int reported15 = 0;
			if (verbose && !reported15)
			{	printf("depth %d: Claim, state %d (line %d)\n",
					(int) depth, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported15 = 1;
				fflush(stdout);
		}	}
#endif
#endif
		reached[3][15] = 1;
		if (!( !((((int)now.answered[0])||((int)now.warned[0])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 7: // STATE 20 - _spin_nvr.tmp:15 - [-end-] (0:0:0 - 1)
		
#if defined(VERI) && !defined(NP)
#if NCLAIMS>1
		{	static int reported20 = 0;
			if (verbose && !reported20)
			{	int nn = (int) ((Pclaim *)pptr(0))->_n;
				printf("depth %ld: Claim %s (%d), state %d (line %d)\n",
					depth, procname[spin_c_typ[nn]], nn, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported20 = 1;
				fflush(stdout);
		}	}
#else
		{	static int reported20 = 0;
			if (verbose && !reported20)
			{	printf("depth %d: Claim, state %d (line %d)\n",
					(int) depth, (int) ((Pclaim *)pptr(0))->_p, src_claim[ (int) ((Pclaim *)pptr(0))->_p ]);
				reported20 = 1;
				fflush(stdout);
		}	}
#endif
#endif
		reached[3][20] = 1;
		if (!delproc(1, II)) continue;
		_m = 3; goto P999; /* 0 */

		 /* PROC :init: */
	case 8: // STATE 1 - protocol.pml:541 - [(run Agent(0))] (0:0:0 - 1)
		IfNotBlocked
		reached[2][1] = 1;
		if (!(addproc(II, 1, 0, 0)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 9: // STATE 2 - protocol.pml:541 - [(run Agent(1))] (0:0:0 - 1)
		IfNotBlocked
		reached[2][2] = 1;
		if (!(addproc(II, 1, 0, 1)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 10: // STATE 3 - protocol.pml:541 - [(run Agent(2))] (0:0:0 - 1)
		IfNotBlocked
		reached[2][3] = 1;
		if (!(addproc(II, 1, 0, 2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 11: // STATE 4 - protocol.pml:541 - [(run Agent(3))] (0:0:0 - 1)
		IfNotBlocked
		reached[2][4] = 1;
		if (!(addproc(II, 1, 0, 3)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 12: // STATE 5 - protocol.pml:541 - [(run Agent(4))] (0:0:0 - 1)
		IfNotBlocked
		reached[2][5] = 1;
		if (!(addproc(II, 1, 0, 4)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 13: // STATE 6 - protocol.pml:541 - [(run Agent(5))] (0:0:0 - 1)
		IfNotBlocked
		reached[2][6] = 1;
		if (!(addproc(II, 1, 0, 5)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 14: // STATE 8 - protocol.pml:543 - [-end-] (0:0:0 - 1)
		IfNotBlocked
		reached[2][8] = 1;
		if (!delproc(1, II)) continue;
		_m = 3; goto P999; /* 0 */

		 /* PROC Monitor */
	case 15: // STATE 1 - protocol.pml:534 - [(!(((((rloc[0]!=2)||failed_ever[0])||((failed_ever[rhelper[((0*2)+0)]]||(((hloc[rhelper[((0*2)+0)]]==2)&&served[((rhelper[((0*2)+0)]*2)+0)])&&hreplied[((rhelper[((0*2)+0)]*2)+0)]))&&(failed_ever[rhelper[((0*2)+1)]]||(((hloc[rhelper[((0*2)+1)]]==2)&&served[((rhelper[((0*2)+1)]*2)+0)])&&hreplied[((rhelper[((0*2)+1)]*2)+0)]))))&&(((rloc[1]!=2)||failed_ever[1])||((failed_ever[rhelper[((1*2)+0)]]||(((hloc[rhelper[((1*2)+0)]]==2)&&served[((rhelper[((1*2)+0)]*2)+1)])&&hreplied[((rhelper[((1*2)+0)]*2)+1)]))&&(failed_ever[rhelper[((1*2)+1)]]||(((hloc[rhelper[((1*2)+1)]]==2)&&served[((rhelper[((1*2)+1)]*2)+1)])&&hreplied[((rhelper[((1*2)+1)]*2)+1)])))))))] (8:0:0 - 1)
		IfNotBlocked
		reached[1][1] = 1;
		if (!( !(((((((int)now.rloc[0])!=2)||((int)now.failed_ever[0]))||((((int)now.failed_ever[ Index(((int)now.rhelper[ Index(((0*2)+0), 4) ]), 6) ])||(((((int)now.hloc[ Index(((int)now.rhelper[ Index(((0*2)+0), 4) ]), 6) ])==2)&&((int)now.served[ Index(((((int)now.rhelper[ Index(((0*2)+0), 4) ])*2)+0), 12) ]))&&((int)now.hreplied[ Index(((((int)now.rhelper[ Index(((0*2)+0), 4) ])*2)+0), 12) ])))&&(((int)now.failed_ever[ Index(((int)now.rhelper[ Index(((0*2)+1), 4) ]), 6) ])||(((((int)now.hloc[ Index(((int)now.rhelper[ Index(((0*2)+1), 4) ]), 6) ])==2)&&((int)now.served[ Index(((((int)now.rhelper[ Index(((0*2)+1), 4) ])*2)+0), 12) ]))&&((int)now.hreplied[ Index(((((int)now.rhelper[ Index(((0*2)+1), 4) ])*2)+0), 12) ])))))&&(((((int)now.rloc[1])!=2)||((int)now.failed_ever[1]))||((((int)now.failed_ever[ Index(((int)now.rhelper[ Index(((1*2)+0), 4) ]), 6) ])||(((((int)now.hloc[ Index(((int)now.rhelper[ Index(((1*2)+0), 4) ]), 6) ])==2)&&((int)now.served[ Index(((((int)now.rhelper[ Index(((1*2)+0), 4) ])*2)+1), 12) ]))&&((int)now.hreplied[ Index(((((int)now.rhelper[ Index(((1*2)+0), 4) ])*2)+1), 12) ])))&&(((int)now.failed_ever[ Index(((int)now.rhelper[ Index(((1*2)+1), 4) ]), 6) ])||(((((int)now.hloc[ Index(((int)now.rhelper[ Index(((1*2)+1), 4) ]), 6) ])==2)&&((int)now.served[ Index(((((int)now.rhelper[ Index(((1*2)+1), 4) ])*2)+1), 12) ]))&&((int)now.hreplied[ Index(((((int)now.rhelper[ Index(((1*2)+1), 4) ])*2)+1), 12) ])))))))))
			continue;
		/* merge: assert(0)(0, 2, 8) */
		reached[1][2] = 1;
		spin_assert(0, "0", II, tt, t);
		/* merge: .(goto)(0, 9, 8) */
		reached[1][9] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 16: // STATE 4 - protocol.pml:535 - [(timeout)] (11:0:0 - 1)
		IfNotBlocked
		reached[1][4] = 1;
		if (!(((trpt->tau)&1)))
			continue;
		/* merge: assert(((((((rdone[0]||failed_ever[0])&&(rdone[1]||failed_ever[1]))&&(failed_ever[2]||((hloc[2]==0)&&!((served[((2*2)+0)]||served[((2*2)+1)])))))&&(failed_ever[3]||((hloc[3]==0)&&!((served[((3*2)+0)]||served[((3*2)+1)])))))&&(failed_ever[4]||((hloc[4]==0)&&!((served[((4*2)+0)]||served[((4*2)+1)])))))&&(failed_ever[5]||((hloc[5]==0)&&!((served[((5*2)+0)]||served[((5*2)+1)]))))))(11, 5, 11) */
		reached[1][5] = 1;
		spin_assert(((((((((int)now.rdone[0])||((int)now.failed_ever[0]))&&(((int)now.rdone[1])||((int)now.failed_ever[1])))&&(((int)now.failed_ever[2])||((((int)now.hloc[2])==0)&& !((((int)now.served[ Index(((2*2)+0), 12) ])||((int)now.served[ Index(((2*2)+1), 12) ]))))))&&(((int)now.failed_ever[3])||((((int)now.hloc[3])==0)&& !((((int)now.served[ Index(((3*2)+0), 12) ])||((int)now.served[ Index(((3*2)+1), 12) ]))))))&&(((int)now.failed_ever[4])||((((int)now.hloc[4])==0)&& !((((int)now.served[ Index(((4*2)+0), 12) ])||((int)now.served[ Index(((4*2)+1), 12) ]))))))&&(((int)now.failed_ever[5])||((((int)now.hloc[5])==0)&& !((((int)now.served[ Index(((5*2)+0), 12) ])||((int)now.served[ Index(((5*2)+1), 12) ])))))), "((((((rdone[0]||failed_ever[0])&&(rdone[1]||failed_ever[1]))&&(failed_ever[2]||((hloc[2]==0)&& !((served[((2*2)+0)]||served[((2*2)+1)])))))&&(failed_ever[3]||((hloc[3]==0)&& !((served[((3*2)+0)]||served[((3*2)+1)])))))&&(failed_ever[4]||((hloc[4]==0)&& !((served[((4*2)+0)]||served[((4*2)+1)])))))&&(failed_ever[5]||((hloc[5]==0)&& !((served[((5*2)+0)]||served[((5*2)+1)])))))", II, tt, t);
		/* merge: goto :b55(11, 6, 11) */
		reached[1][6] = 1;
		;
		_m = 1; goto P999; /* 2 */
	case 17: // STATE 11 - protocol.pml:537 - [-end-] (0:0:0 - 2)
		IfNotBlocked
		reached[1][11] = 1;
		if (!delproc(1, II)) continue;
		_m = 3; goto P999; /* 0 */

		 /* PROC Agent */
	case 18: // STATE 1 - protocol.pml:473 - [assert((((((2*1)<4)&&((1+(1000/500))<=(3*(1000/500))))&&((60000/500)>(4+(2*1))))&&((60000/500)>((3*(1000/500))+1))))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1] = 1;
		spin_assert((((((2*1)<4)&&((1+(1000/500))<=(3*(1000/500))))&&((60000/500)>(4+(2*1))))&&((60000/500)>((3*(1000/500))+1))), "(((((2*1)<4)&&((1+(1000/500))<=(3*(1000/500))))&&((60000/500)>(4+(2*1))))&&((60000/500)>((3*(1000/500))+1)))", II, tt, t);
		_m = 3; goto P999; /* 0 */
	case 19: // STATE 2 - protocol.pml:476 - [link[((0*6)+me)]?k,x,y] (366:0:4 - 1)
		reached[0][2] = 1;
		if (q_len(now.link[ Index(((0*6)+((int)((P0 *)_this)->me)), 36) ]) == 0) continue;

		XX=1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((P0 *)_this)->k;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->x);
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->y);
		;
		((P0 *)_this)->k = qrecv(now.link[ Index(((0*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, 0);
#ifdef VAR_RANGES
		logval("Agent:k", ((P0 *)_this)->k);
#endif
		;
		((P0 *)_this)->x = qrecv(now.link[ Index(((0*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, 0);
#ifdef VAR_RANGES
		logval("Agent:x", ((int)((P0 *)_this)->x));
#endif
		;
		((P0 *)_this)->y = qrecv(now.link[ Index(((0*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, 1);
#ifdef VAR_RANGES
		logval("Agent:y", ((int)((P0 *)_this)->y));
#endif
		;
		
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[32];
			sprintf(simvals, "%d?", now.link[ Index(((0*6)+((int)((P0 *)_this)->me)), 36) ]);
		sprintf(simtmp, "%d", ((P0 *)_this)->k); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->x)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->y)); strcat(simvals, simtmp);		}
#endif
		;
		/* merge: inq[me] = (inq[me]-1)(0, 3, 366) */
		reached[0][3] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.inq[ Index(((P0 *)_this)->me, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ])-1);
#ifdef VAR_RANGES
		logval("inq[Agent:me]", ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 4; goto P999; /* 1 */
	case 20: // STATE 4 - protocol.pml:429 - [((k==WARN))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][4] = 1;
		if (!((((P0 *)_this)->k==1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 21: // STATE 5 - protocol.pml:131 - [(kf[((me*6)+x)])] (0:0:1 - 1)
		IfNotBlocked
		reached[0][5] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ])))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 22: // STATE 6 - protocol.pml:131 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][6] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 186, 2997) */
		reached[0][186] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 23: // STATE 186 - protocol.pml:195 - [.(goto)] (0:2997:0 - 11)
		IfNotBlocked
		reached[0][186] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 24: // STATE 8 - protocol.pml:133 - [kf[((me*6)+x)] = 1] (0:183:2 - 1)
		IfNotBlocked
		reached[0][8] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = 1;
#ifdef VAR_RANGES
		logval("kf[((Agent:me*6)+Agent:x)]", ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		/* merge: kc[((me*6)+x)] = (y==M_CRASH)(183, 9, 183) */
		reached[0][9] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = (((int)((P0 *)_this)->y)==6);
#ifdef VAR_RANGES
		logval("kc[((Agent:me*6)+Agent:x)]", ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 25: // STATE 10 - protocol.pml:136 - [((((me<2)&&ractive[me])&&!(rinside[me])))] (22:0:1 - 1)
		IfNotBlocked
		reached[0][10] = 1;
		if (!((((((int)((P0 *)_this)->me)<2)&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&& !(((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ])))))
			continue;
		/* merge: j = 0(0, 11, 22) */
		reached[0][11] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 23, 22) */
		reached[0][23] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 26: // STATE 12 - protocol.pml:140 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][12] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 27: // STATE 13 - protocol.pml:142 - [((((rreplied[me]>>j)&1)&&(rhelper[((me*2)+j)]==x)))] (22:0:2 - 1)
		IfNotBlocked
		reached[0][13] = 1;
		if (!((((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->j))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 4) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: rreplied[me] = (rreplied[me]&~((1<<j)))(22, 14, 22) */
		reached[0][14] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])& ~((1<<((int)((P0 *)_this)->j))));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(22, 18, 22) */
		reached[0][18] = 1;
		;
		/* merge: j = (j+1)(22, 19, 22) */
		reached[0][19] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 23, 22) */
		reached[0][23] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 28: // STATE 16 - protocol.pml:144 - [(1)] (22:0:1 - 1)
		IfNotBlocked
		reached[0][16] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(22, 18, 22) */
		reached[0][18] = 1;
		;
		/* merge: j = (j+1)(22, 19, 22) */
		reached[0][19] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 23, 22) */
		reached[0][23] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 29: // STATE 19 - protocol.pml:146 - [j = (j+1)] (0:22:1 - 3)
		IfNotBlocked
		reached[0][19] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 23, 22) */
		reached[0][23] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 30: // STATE 25 - protocol.pml:150 - [(((x>=2)&&(((3&~(rreplied[me]))>>((x/2)-1))&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][25] = 1;
		if (!(((((int)((P0 *)_this)->x)>=2)&&(((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))>>((((int)((P0 *)_this)->x)/2)-1))&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 31: // STATE 26 - protocol.pml:211 - [chi = ( (1) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][26] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (1) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 32: // STATE 27 - protocol.pml:213 - [(1)] (52:0:2 - 1)
		IfNotBlocked
		reached[0][27] = 1;
		if (!(1))
			continue;
		/* merge: rresends[me] = 1(52, 28, 52) */
		reached[0][28] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(52, 32, 52) */
		reached[0][32] = 1;
		;
		/* merge: i = 2(52, 33, 52) */
		reached[0][33] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 53, 52) */
		reached[0][53] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 33: // STATE 30 - protocol.pml:214 - [requested[me] = 1] (0:52:2 - 1)
		IfNotBlocked
		reached[0][30] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(52, 32, 52) */
		reached[0][32] = 1;
		;
		/* merge: i = 2(52, 33, 52) */
		reached[0][33] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 53, 52) */
		reached[0][53] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 34: // STATE 33 - protocol.pml:216 - [i = 2] (0:52:1 - 3)
		IfNotBlocked
		reached[0][33] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 53, 52) */
		reached[0][53] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 35: // STATE 34 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][34] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 36: // STATE 35 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][35] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 37: // STATE 36 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (38:0:0 - 1)
		IfNotBlocked
		reached[0][36] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 37, 38) */
		reached[0][37] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 38: // STATE 38 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (52:0:2 - 1)
		IfNotBlocked
		reached[0][38] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(52, 39, 52) */
		reached[0][39] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(52, 43, 52) */
		reached[0][43] = 1;
		;
		/* merge: .(goto)(52, 48, 52) */
		reached[0][48] = 1;
		;
		/* merge: i = (i+1)(52, 49, 52) */
		reached[0][49] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 53, 52) */
		reached[0][53] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 39: // STATE 41 - protocol.pml:124 - [(1)] (52:0:1 - 1)
		IfNotBlocked
		reached[0][41] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(52, 43, 52) */
		reached[0][43] = 1;
		;
		/* merge: .(goto)(52, 48, 52) */
		reached[0][48] = 1;
		;
		/* merge: i = (i+1)(52, 49, 52) */
		reached[0][49] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 53, 52) */
		reached[0][53] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 40: // STATE 46 - protocol.pml:221 - [(1)] (52:0:1 - 1)
		IfNotBlocked
		reached[0][46] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(52, 48, 52) */
		reached[0][48] = 1;
		;
		/* merge: i = (i+1)(52, 49, 52) */
		reached[0][49] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 53, 52) */
		reached[0][53] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 41: // STATE 49 - protocol.pml:223 - [i = (i+1)] (0:52:1 - 5)
		IfNotBlocked
		reached[0][49] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 53, 52) */
		reached[0][53] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 42: // STATE 57 - protocol.pml:151 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][57] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 59, 2997) */
		reached[0][59] = 1;
		;
		/* merge: .(goto)(2997, 184, 2997) */
		reached[0][184] = 1;
		;
		/* merge: .(goto)(2997, 186, 2997) */
		reached[0][186] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 43: // STATE 60 - protocol.pml:153 - [((me>=2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][60] = 1;
		if (!((((int)((P0 *)_this)->me)>=2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 44: // STATE 61 - protocol.pml:156 - [(((x<2)&&served[((me*2)+x)]))] (68:0:2 - 1)
		IfNotBlocked
		reached[0][61] = 1;
		if (!(((((int)((P0 *)_this)->x)<2)&&((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))
			continue;
		/* merge: served[((me*2)+x)] = 0(68, 62, 68) */
		reached[0][62] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(68, 63, 68) */
		reached[0][63] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 45: // STATE 64 - protocol.pml:160 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (178:0:2 - 1)
		IfNotBlocked
		reached[0][64] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(178, 65, 178) */
		reached[0][65] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(178, 69, 178) */
		reached[0][69] = 1;
		;
		/* merge: .(goto)(178, 73, 178) */
		reached[0][73] = 1;
		;
		/* merge: j = 0(178, 74, 178) */
		reached[0][74] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 46: // STATE 67 - protocol.pml:161 - [(1)] (178:0:1 - 1)
		IfNotBlocked
		reached[0][67] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(178, 69, 178) */
		reached[0][69] = 1;
		;
		/* merge: .(goto)(178, 73, 178) */
		reached[0][73] = 1;
		;
		/* merge: j = 0(178, 74, 178) */
		reached[0][74] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 47: // STATE 71 - protocol.pml:163 - [(1)] (178:0:1 - 1)
		IfNotBlocked
		reached[0][71] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(178, 73, 178) */
		reached[0][73] = 1;
		;
		/* merge: j = 0(178, 74, 178) */
		reached[0][74] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 48: // STATE 74 - protocol.pml:167 - [j = 0] (0:178:1 - 5)
		IfNotBlocked
		reached[0][74] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 49: // STATE 75 - protocol.pml:169 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][75] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 50: // STATE 76 - protocol.pml:171 - [((j==x))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][76] = 1;
		if (!((((int)((P0 *)_this)->j)==((int)((P0 *)_this)->x))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 51: // STATE 77 - protocol.pml:266 - [ex[((me*2)+j)] = 0] (0:178:13 - 1)
		IfNotBlocked
		reached[0][77] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+j)] = 0(178, 78, 178) */
		reached[0][78] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+Agent:j)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+j)] = 0(178, 79, 178) */
		reached[0][79] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+Agent:j)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+j)] = 0(178, 80, 178) */
		reached[0][80] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+j)] = 0(178, 81, 178) */
		reached[0][81] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+Agent:j)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+j)] = 0(178, 82, 178) */
		reached[0][82] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+j)] = 0(178, 83, 178) */
		reached[0][83] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = 0(178, 84, 178) */
		reached[0][84] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = 0(178, 85, 178) */
		reached[0][85] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(178, 86, 178) */
		reached[0][86] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+j)] = 0(178, 87, 178) */
		reached[0][87] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = 0(178, 88, 178) */
		reached[0][88] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(178, 174, 178) */
		reached[0][174] = 1;
		;
		/* merge: j = (j+1)(178, 175, 178) */
		reached[0][175] = 1;
		(trpt+1)->bup.ovals[12] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 14 */
	case 52: // STATE 91 - protocol.pml:173 - [cand[((me*2)+j)] = (cand[((me*2)+j)]&~((1<<x)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][91] = 1;
		(trpt+1)->bup.oval = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])& ~((1<<((int)((P0 *)_this)->x))));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 53: // STATE 92 - protocol.pml:175 - [(((dec[((me*2)+j)]&&hw[((me*2)+j)])&&(winner[((me*2)+j)]==x)))] (171:0:1 - 1)
		IfNotBlocked
		reached[0][92] = 1;
		if (!(((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: hw[((me*2)+j)] = 0(0, 93, 171) */
		reached[0][93] = 1;
		(trpt+1)->bup.oval = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 97, 171) */
		reached[0][97] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 54: // STATE 98 - protocol.pml:179 - [((((ex[((me*2)+j)]&&!(dec[((me*2)+j)]))&&anyb[((me*2)+j)])&&(bbid[((me*2)+j)]==x)))] (167:0:2 - 1)
		IfNotBlocked
		reached[0][98] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))&&((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: bfrom[((me*2)+j)] = 0(167, 99, 167) */
		reached[0][99] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(167, 100, 167) */
		reached[0][100] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 55: // STATE 101 - protocol.pml:183 - [((bsent[((me*2)+j)]&&((cand[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][101] = 1;
		if (!((((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 56: // STATE 102 - protocol.pml:293 - [(broken[me])] (145:0:4 - 1)
		IfNotBlocked
		reached[0][102] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(145, 103, 145) */
		reached[0][103] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(145, 122, 145) */
		reached[0][122] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(145, 124, 145) */
		reached[0][124] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(145, 125, 145) */
		reached[0][125] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(145, 126, 145) */
		reached[0][126] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 57: // STATE 105 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (145:0:4 - 1)
		IfNotBlocked
		reached[0][105] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+j)])) -> (0) : (3) )(145, 106, 145) */
		reached[0][106] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(145, 120, 145) */
		reached[0][120] = 1;
		;
		/* merge: .(goto)(145, 122, 145) */
		reached[0][122] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(145, 124, 145) */
		reached[0][124] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(145, 125, 145) */
		reached[0][125] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(145, 126, 145) */
		reached[0][126] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 58: // STATE 108 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (145:0:4 - 1)
		IfNotBlocked
		reached[0][108] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(145, 109, 145) */
		reached[0][109] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(145, 118, 145) */
		reached[0][118] = 1;
		;
		/* merge: .(goto)(145, 120, 145) */
		reached[0][120] = 1;
		;
		/* merge: .(goto)(145, 122, 145) */
		reached[0][122] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(145, 124, 145) */
		reached[0][124] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(145, 125, 145) */
		reached[0][125] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(145, 126, 145) */
		reached[0][126] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 59: // STATE 110 - protocol.pml:301 - [((hloc[me]!=0))] (145:0:4 - 1)
		IfNotBlocked
		reached[0][110] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(145, 111, 145) */
		reached[0][111] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(145, 118, 145) */
		reached[0][118] = 1;
		;
		/* merge: .(goto)(145, 120, 145) */
		reached[0][120] = 1;
		;
		/* merge: .(goto)(145, 122, 145) */
		reached[0][122] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(145, 124, 145) */
		reached[0][124] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(145, 125, 145) */
		reached[0][125] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(145, 126, 145) */
		reached[0][126] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 60: // STATE 113 - protocol.pml:302 - [cost = 1] (0:145:4 - 1)
		IfNotBlocked
		reached[0][113] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(145, 116, 145) */
		reached[0][116] = 1;
		;
		/* merge: .(goto)(145, 118, 145) */
		reached[0][118] = 1;
		;
		/* merge: .(goto)(145, 120, 145) */
		reached[0][120] = 1;
		;
		/* merge: .(goto)(145, 122, 145) */
		reached[0][122] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(145, 124, 145) */
		reached[0][124] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(145, 125, 145) */
		reached[0][125] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(145, 126, 145) */
		reached[0][126] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 61: // STATE 114 - protocol.pml:302 - [cost = 2] (0:145:4 - 1)
		IfNotBlocked
		reached[0][114] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(145, 116, 145) */
		reached[0][116] = 1;
		;
		/* merge: .(goto)(145, 118, 145) */
		reached[0][118] = 1;
		;
		/* merge: .(goto)(145, 120, 145) */
		reached[0][120] = 1;
		;
		/* merge: .(goto)(145, 122, 145) */
		reached[0][122] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(145, 124, 145) */
		reached[0][124] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(145, 125, 145) */
		reached[0][125] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(145, 126, 145) */
		reached[0][126] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 62: // STATE 124 - protocol.pml:311 - [bsent[((me*2)+j)] = 1] (0:145:3 - 10)
		IfNotBlocked
		reached[0][124] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(145, 125, 145) */
		reached[0][125] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(145, 126, 145) */
		reached[0][126] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 63: // STATE 127 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][127] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 64: // STATE 128 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+j)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][128] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 65: // STATE 129 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (131:0:0 - 1)
		IfNotBlocked
		reached[0][129] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 130, 131) */
		reached[0][130] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 66: // STATE 131 - protocol.pml:122 - [link[((me*6)+i)]!4,j,cost] (145:0:2 - 1)
		IfNotBlocked
		reached[0][131] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->j)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, ((int)((P0 *)_this)->j), ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(145, 132, 145) */
		reached[0][132] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(145, 136, 145) */
		reached[0][136] = 1;
		;
		/* merge: .(goto)(145, 141, 145) */
		reached[0][141] = 1;
		;
		/* merge: i = (i+1)(145, 142, 145) */
		reached[0][142] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 67: // STATE 134 - protocol.pml:124 - [(1)] (145:0:1 - 1)
		IfNotBlocked
		reached[0][134] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(145, 136, 145) */
		reached[0][136] = 1;
		;
		/* merge: .(goto)(145, 141, 145) */
		reached[0][141] = 1;
		;
		/* merge: i = (i+1)(145, 142, 145) */
		reached[0][142] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 68: // STATE 139 - protocol.pml:316 - [(1)] (145:0:1 - 1)
		IfNotBlocked
		reached[0][139] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(145, 141, 145) */
		reached[0][141] = 1;
		;
		/* merge: i = (i+1)(145, 142, 145) */
		reached[0][142] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 69: // STATE 142 - protocol.pml:316 - [i = (i+1)] (0:145:1 - 5)
		IfNotBlocked
		reached[0][142] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 146, 145) */
		reached[0][146] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 70: // STATE 148 - protocol.pml:273 - [ex[((me*2)+j)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][148] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 71: // STATE 149 - protocol.pml:275 - [((dec[((me*2)+j)]||((bfrom[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][149] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 72: // STATE 150 - protocol.pml:275 - [(1)] (178:0:1 - 1)
		IfNotBlocked
		reached[0][150] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(178, 162, 178) */
		reached[0][162] = 1;
		;
		/* merge: .(goto)(178, 168, 178) */
		reached[0][168] = 1;
		;
		/* merge: .(goto)(178, 172, 178) */
		reached[0][172] = 1;
		;
		/* merge: .(goto)(178, 174, 178) */
		reached[0][174] = 1;
		;
		/* merge: j = (j+1)(178, 175, 178) */
		reached[0][175] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 73: // STATE 152 - protocol.pml:277 - [bfrom[((me*2)+j)] = (bfrom[((me*2)+j)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][152] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 74: // STATE 153 - protocol.pml:280 - [(((!(anyb[((me*2)+j)])||(cost<bcost[((me*2)+j)]))||((cost==bcost[((me*2)+j)])&&(me<bbid[((me*2)+j)]))))] (178:0:4 - 1)
		IfNotBlocked
		reached[0][153] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+j)] = 1(178, 154, 178) */
		reached[0][154] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = cost(178, 155, 178) */
		reached[0][155] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = me(178, 156, 178) */
		reached[0][156] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(178, 160, 178) */
		reached[0][160] = 1;
		;
		/* merge: .(goto)(178, 162, 178) */
		reached[0][162] = 1;
		;
		/* merge: .(goto)(178, 168, 178) */
		reached[0][168] = 1;
		;
		/* merge: .(goto)(178, 172, 178) */
		reached[0][172] = 1;
		;
		/* merge: .(goto)(178, 174, 178) */
		reached[0][174] = 1;
		;
		/* merge: j = (j+1)(178, 175, 178) */
		reached[0][175] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 10 */
	case 75: // STATE 158 - protocol.pml:284 - [(1)] (178:0:1 - 1)
		IfNotBlocked
		reached[0][158] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(178, 160, 178) */
		reached[0][160] = 1;
		;
		/* merge: .(goto)(178, 162, 178) */
		reached[0][162] = 1;
		;
		/* merge: .(goto)(178, 168, 178) */
		reached[0][168] = 1;
		;
		/* merge: .(goto)(178, 172, 178) */
		reached[0][172] = 1;
		;
		/* merge: .(goto)(178, 174, 178) */
		reached[0][174] = 1;
		;
		/* merge: j = (j+1)(178, 175, 178) */
		reached[0][175] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 76: // STATE 166 - protocol.pml:184 - [(1)] (178:0:1 - 1)
		IfNotBlocked
		reached[0][166] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(178, 168, 178) */
		reached[0][168] = 1;
		;
		/* merge: .(goto)(178, 172, 178) */
		reached[0][172] = 1;
		;
		/* merge: .(goto)(178, 174, 178) */
		reached[0][174] = 1;
		;
		/* merge: j = (j+1)(178, 175, 178) */
		reached[0][175] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 77: // STATE 170 - protocol.pml:186 - [(1)] (178:0:1 - 1)
		IfNotBlocked
		reached[0][170] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(178, 172, 178) */
		reached[0][172] = 1;
		;
		/* merge: .(goto)(178, 174, 178) */
		reached[0][174] = 1;
		;
		/* merge: j = (j+1)(178, 175, 178) */
		reached[0][175] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 78: // STATE 175 - protocol.pml:189 - [j = (j+1)] (0:178:1 - 11)
		IfNotBlocked
		reached[0][175] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 179, 178) */
		reached[0][179] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 79: // STATE 182 - protocol.pml:192 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][182] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 184, 2997) */
		reached[0][184] = 1;
		;
		/* merge: .(goto)(2997, 186, 2997) */
		reached[0][186] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 80: // STATE 365 - protocol.pml:435 - [.(goto)] (0:2997:0 - 5)
		IfNotBlocked
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 81: // STATE 188 - protocol.pml:430 - [((k==REQ))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][188] = 1;
		if (!((((P0 *)_this)->k==5)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 82: // STATE 189 - protocol.pml:325 - [((broken[me]||(((x>>((me/2)-1))&1)==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][189] = 1;
		if (!((((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])||(((((int)((P0 *)_this)->x)>>((((int)((P0 *)_this)->me)/2)-1))&1)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 83: // STATE 192 - protocol.pml:328 - [((((ex[((me*2)+0)]&&dec[((me*2)+0)])&&hw[((me*2)+0)])&&(y==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][192] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&&(((int)((P0 *)_this)->y)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 84: // STATE 194 - protocol.pml:329 - [((ex[((me*2)+0)]&&dec[((me*2)+0)]))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][194] = 1;
		if (!((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 85: // STATE 195 - protocol.pml:266 - [ex[((me*2)+0)] = 0] (0:294:13 - 1)
		IfNotBlocked
		reached[0][195] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+0)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+0)] = 0(294, 196, 294) */
		reached[0][196] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+0)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+0)] = 0(294, 197, 294) */
		reached[0][197] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+0)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+0)] = 0(294, 198, 294) */
		reached[0][198] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+0)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+0)] = 0(294, 199, 294) */
		reached[0][199] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+0)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+0)] = 0(294, 200, 294) */
		reached[0][200] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+0)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+0)] = 0(294, 201, 294) */
		reached[0][201] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+0)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+0)] = 0(294, 202, 294) */
		reached[0][202] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+0)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+0)] = 0(294, 203, 294) */
		reached[0][203] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+0)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+0)] = 0(294, 204, 294) */
		reached[0][204] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+0)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+0)] = 0(294, 205, 294) */
		reached[0][205] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+0)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+0)] = 0(294, 206, 294) */
		reached[0][206] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+0)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: .(goto)(294, 211, 294) */
		reached[0][211] = 1;
		;
		/* merge: ex[((me*2)+0)] = 1(294, 212, 294) */
		reached[0][212] = 1;
		(trpt+1)->bup.ovals[12] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+0)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 13 */
	case 86: // STATE 209 - protocol.pml:330 - [(1)] (294:0:1 - 1)
		IfNotBlocked
		reached[0][209] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(294, 211, 294) */
		reached[0][211] = 1;
		;
		/* merge: ex[((me*2)+0)] = 1(294, 212, 294) */
		reached[0][212] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+0)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 87: // STATE 212 - protocol.pml:332 - [ex[((me*2)+0)] = 1] (0:294:1 - 3)
		IfNotBlocked
		reached[0][212] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+0)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 88: // STATE 213 - protocol.pml:334 - [(bsent[((me*2)+0)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][213] = 1;
		if (!(((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 89: // STATE 216 - protocol.pml:336 - [hreq[((me*2)+0)] = 1] (0:228:2 - 1)
		IfNotBlocked
		reached[0][216] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+0)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: i = 2(228, 217, 228) */
		reached[0][217] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 229, 228) */
		reached[0][229] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 90: // STATE 218 - protocol.pml:339 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][218] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 91: // STATE 219 - protocol.pml:340 - [((((i>=2)&&(((i/2)-1)==((me/2)-1)))&&!(kf[((me*6)+i)])))] (228:0:2 - 1)
		IfNotBlocked
		reached[0][219] = 1;
		if (!((((((int)((P0 *)_this)->i)>=2)&&(((((int)((P0 *)_this)->i)/2)-1)==((((int)((P0 *)_this)->me)/2)-1)))&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		/* merge: cand[((me*2)+0)] = (cand[((me*2)+0)]|(1<<i))(228, 220, 228) */
		reached[0][220] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])|(1<<((int)((P0 *)_this)->i)));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+0)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: .(goto)(228, 224, 228) */
		reached[0][224] = 1;
		;
		/* merge: i = (i+1)(228, 225, 228) */
		reached[0][225] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 229, 228) */
		reached[0][229] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 92: // STATE 222 - protocol.pml:341 - [(1)] (228:0:1 - 1)
		IfNotBlocked
		reached[0][222] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(228, 224, 228) */
		reached[0][224] = 1;
		;
		/* merge: i = (i+1)(228, 225, 228) */
		reached[0][225] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 229, 228) */
		reached[0][229] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 93: // STATE 225 - protocol.pml:342 - [i = (i+1)] (0:228:1 - 3)
		IfNotBlocked
		reached[0][225] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 229, 228) */
		reached[0][229] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 94: // STATE 231 - protocol.pml:293 - [(broken[me])] (274:0:4 - 1)
		IfNotBlocked
		reached[0][231] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(274, 232, 274) */
		reached[0][232] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(274, 251, 274) */
		reached[0][251] = 1;
		;
		/* merge: bsent[((me*2)+0)] = 1(274, 253, 274) */
		reached[0][253] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+0)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+0)] = (cost==0)(274, 254, 274) */
		reached[0][254] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+0)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: i = 2(274, 255, 274) */
		reached[0][255] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 95: // STATE 234 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (274:0:4 - 1)
		IfNotBlocked
		reached[0][234] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+0)])) -> (0) : (3) )(274, 235, 274) */
		reached[0][235] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(274, 249, 274) */
		reached[0][249] = 1;
		;
		/* merge: .(goto)(274, 251, 274) */
		reached[0][251] = 1;
		;
		/* merge: bsent[((me*2)+0)] = 1(274, 253, 274) */
		reached[0][253] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+0)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+0)] = (cost==0)(274, 254, 274) */
		reached[0][254] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+0)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: i = 2(274, 255, 274) */
		reached[0][255] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 96: // STATE 237 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (274:0:4 - 1)
		IfNotBlocked
		reached[0][237] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(274, 238, 274) */
		reached[0][238] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(274, 247, 274) */
		reached[0][247] = 1;
		;
		/* merge: .(goto)(274, 249, 274) */
		reached[0][249] = 1;
		;
		/* merge: .(goto)(274, 251, 274) */
		reached[0][251] = 1;
		;
		/* merge: bsent[((me*2)+0)] = 1(274, 253, 274) */
		reached[0][253] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+0)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+0)] = (cost==0)(274, 254, 274) */
		reached[0][254] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+0)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: i = 2(274, 255, 274) */
		reached[0][255] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 97: // STATE 239 - protocol.pml:301 - [((hloc[me]!=0))] (274:0:4 - 1)
		IfNotBlocked
		reached[0][239] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(274, 240, 274) */
		reached[0][240] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(274, 247, 274) */
		reached[0][247] = 1;
		;
		/* merge: .(goto)(274, 249, 274) */
		reached[0][249] = 1;
		;
		/* merge: .(goto)(274, 251, 274) */
		reached[0][251] = 1;
		;
		/* merge: bsent[((me*2)+0)] = 1(274, 253, 274) */
		reached[0][253] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+0)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+0)] = (cost==0)(274, 254, 274) */
		reached[0][254] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+0)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: i = 2(274, 255, 274) */
		reached[0][255] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 98: // STATE 242 - protocol.pml:302 - [cost = 1] (0:274:4 - 1)
		IfNotBlocked
		reached[0][242] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(274, 245, 274) */
		reached[0][245] = 1;
		;
		/* merge: .(goto)(274, 247, 274) */
		reached[0][247] = 1;
		;
		/* merge: .(goto)(274, 249, 274) */
		reached[0][249] = 1;
		;
		/* merge: .(goto)(274, 251, 274) */
		reached[0][251] = 1;
		;
		/* merge: bsent[((me*2)+0)] = 1(274, 253, 274) */
		reached[0][253] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+0)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+0)] = (cost==0)(274, 254, 274) */
		reached[0][254] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+0)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: i = 2(274, 255, 274) */
		reached[0][255] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 99: // STATE 243 - protocol.pml:302 - [cost = 2] (0:274:4 - 1)
		IfNotBlocked
		reached[0][243] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(274, 245, 274) */
		reached[0][245] = 1;
		;
		/* merge: .(goto)(274, 247, 274) */
		reached[0][247] = 1;
		;
		/* merge: .(goto)(274, 249, 274) */
		reached[0][249] = 1;
		;
		/* merge: .(goto)(274, 251, 274) */
		reached[0][251] = 1;
		;
		/* merge: bsent[((me*2)+0)] = 1(274, 253, 274) */
		reached[0][253] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+0)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+0)] = (cost==0)(274, 254, 274) */
		reached[0][254] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+0)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: i = 2(274, 255, 274) */
		reached[0][255] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 100: // STATE 253 - protocol.pml:311 - [bsent[((me*2)+0)] = 1] (0:274:3 - 10)
		IfNotBlocked
		reached[0][253] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+0)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+0)] = (cost==0)(274, 254, 274) */
		reached[0][254] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+0)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: i = 2(274, 255, 274) */
		reached[0][255] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 101: // STATE 256 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][256] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 102: // STATE 257 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+0)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][257] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 103: // STATE 258 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (260:0:0 - 1)
		IfNotBlocked
		reached[0][258] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 259, 260) */
		reached[0][259] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 104: // STATE 260 - protocol.pml:122 - [link[((me*6)+i)]!4,0,cost] (274:0:2 - 1)
		IfNotBlocked
		reached[0][260] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, 0, ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(274, 261, 274) */
		reached[0][261] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(274, 265, 274) */
		reached[0][265] = 1;
		;
		/* merge: .(goto)(274, 270, 274) */
		reached[0][270] = 1;
		;
		/* merge: i = (i+1)(274, 271, 274) */
		reached[0][271] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 105: // STATE 263 - protocol.pml:124 - [(1)] (274:0:1 - 1)
		IfNotBlocked
		reached[0][263] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(274, 265, 274) */
		reached[0][265] = 1;
		;
		/* merge: .(goto)(274, 270, 274) */
		reached[0][270] = 1;
		;
		/* merge: i = (i+1)(274, 271, 274) */
		reached[0][271] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 106: // STATE 268 - protocol.pml:316 - [(1)] (274:0:1 - 1)
		IfNotBlocked
		reached[0][268] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(274, 270, 274) */
		reached[0][270] = 1;
		;
		/* merge: i = (i+1)(274, 271, 274) */
		reached[0][271] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 107: // STATE 271 - protocol.pml:316 - [i = (i+1)] (0:274:1 - 5)
		IfNotBlocked
		reached[0][271] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 275, 274) */
		reached[0][275] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 108: // STATE 277 - protocol.pml:273 - [ex[((me*2)+0)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][277] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+0)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 109: // STATE 278 - protocol.pml:275 - [((dec[((me*2)+0)]||((bfrom[((me*2)+0)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][278] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 110: // STATE 281 - protocol.pml:277 - [bfrom[((me*2)+0)] = (bfrom[((me*2)+0)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][281] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+0)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 111: // STATE 282 - protocol.pml:280 - [(((!(anyb[((me*2)+0)])||(cost<bcost[((me*2)+0)]))||((cost==bcost[((me*2)+0)])&&(me<bbid[((me*2)+0)]))))] (298:0:3 - 1)
		IfNotBlocked
		reached[0][282] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+0)] = 1(298, 283, 298) */
		reached[0][283] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+0)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+0)] = cost(298, 284, 298) */
		reached[0][284] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+0), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+0)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+0)] = me(298, 285, 298) */
		reached[0][285] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+0), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+0)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 289, 298) */
		reached[0][289] = 1;
		;
		/* merge: .(goto)(0, 291, 298) */
		reached[0][291] = 1;
		;
		/* merge: .(goto)(0, 295, 298) */
		reached[0][295] = 1;
		;
		/* merge: .(goto)(0, 297, 298) */
		reached[0][297] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 112: // STATE 298 - protocol.pml:348 - [(1)] (2997:0:0 - 11)
		IfNotBlocked
		reached[0][298] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 113: // STATE 300 - protocol.pml:431 - [((k==BID))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][300] = 1;
		if (!((((P0 *)_this)->k==4)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 114: // STATE 301 - protocol.pml:273 - [ex[((me*2)+x)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][301] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:x)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 115: // STATE 302 - protocol.pml:275 - [((dec[((me*2)+x)]||((bfrom[((me*2)+x)]>>0)&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][302] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])>>0)&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 116: // STATE 303 - protocol.pml:275 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][303] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 315, 2997) */
		reached[0][315] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 117: // STATE 315 - protocol.pml:287 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][315] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 118: // STATE 305 - protocol.pml:277 - [bfrom[((me*2)+x)] = (bfrom[((me*2)+x)]|(1<<0))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][305] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])|(1<<0));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:x)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 119: // STATE 306 - protocol.pml:280 - [(((!(anyb[((me*2)+x)])||(y<bcost[((me*2)+x)]))||((y==bcost[((me*2)+x)])&&(0<bbid[((me*2)+x)]))))] (2997:0:3 - 1)
		IfNotBlocked
		reached[0][306] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))||(((int)((P0 *)_this)->y)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))||((((int)((P0 *)_this)->y)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))&&(0<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+x)] = 1(2997, 307, 2997) */
		reached[0][307] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:x)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+x)] = y(2997, 308, 2997) */
		reached[0][308] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = ((int)((P0 *)_this)->y);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:x)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+x)] = 0(2997, 309, 2997) */
		reached[0][309] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:x)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 313, 2997) */
		reached[0][313] = 1;
		;
		/* merge: .(goto)(2997, 315, 2997) */
		reached[0][315] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 120: // STATE 311 - protocol.pml:284 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][311] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 313, 2997) */
		reached[0][313] = 1;
		;
		/* merge: .(goto)(2997, 315, 2997) */
		reached[0][315] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 121: // STATE 317 - protocol.pml:432 - [((k==REPLY))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][317] = 1;
		if (!((((P0 *)_this)->k==3)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 122: // STATE 318 - protocol.pml:231 - [(kf[((me*6)+0)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][318] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 123: // STATE 319 - protocol.pml:231 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][319] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 347, 2997) */
		reached[0][347] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 124: // STATE 347 - protocol.pml:245 - [.(goto)] (0:2997:0 - 10)
		IfNotBlocked
		reached[0][347] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 125: // STATE 320 - protocol.pml:232 - [((!(ractive[me])||(((rreplied[me]>>y)&1)&&(rhelper[((me*2)+y)]!=0))))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][320] = 1;
		if (!(( !(((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))||(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ])!=0)))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 126: // STATE 321 - protocol.pml:236 - [((ractive[me]&&rinside[me]))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][321] = 1;
		if (!((((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ])&&((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ]))))
			continue;
		/* merge: rextra[me] = (rextra[me]|(1<<0))(2997, 322, 2997) */
		reached[0][322] = 1;
		(trpt+1)->bup.oval = ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<0));
#ifdef VAR_RANGES
		logval("rextra[Agent:me]", ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 334, 2997) */
		reached[0][334] = 1;
		;
		/* merge: .(goto)(2997, 347, 2997) */
		reached[0][347] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 127: // STATE 324 - protocol.pml:120 - [(!(kc[((me*6)+0)]))] (326:0:0 - 1)
		IfNotBlocked
		reached[0][324] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+0)]))(0, 325, 326) */
		reached[0][325] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ])), "(!q_full(link[((me*6)+0)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 128: // STATE 326 - protocol.pml:122 - [link[((me*6)+0)]!2,me,0] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][326] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]);
		sprintf(simtmp, "%d", 2); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->me)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ], 0, 2, ((int)((P0 *)_this)->me), 0, 3);
		/* merge: inq[0] = (inq[0]+1)(2997, 327, 2997) */
		reached[0][327] = 1;
		(trpt+1)->bup.oval = ((int)now.inq[0]);
		now.inq[0] = (((int)now.inq[0])+1);
#ifdef VAR_RANGES
		logval("inq[0]", ((int)now.inq[0]));
#endif
		;
		/* merge: .(goto)(2997, 331, 2997) */
		reached[0][331] = 1;
		;
		/* merge: .(goto)(2997, 334, 2997) */
		reached[0][334] = 1;
		;
		/* merge: .(goto)(2997, 347, 2997) */
		reached[0][347] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 129: // STATE 329 - protocol.pml:124 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][329] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 331, 2997) */
		reached[0][331] = 1;
		;
		/* merge: .(goto)(2997, 334, 2997) */
		reached[0][334] = 1;
		;
		/* merge: .(goto)(2997, 347, 2997) */
		reached[0][347] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 130: // STATE 335 - protocol.pml:239 - [(((rreplied[me]>>y)&1))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][335] = 1;
		if (!(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 131: // STATE 336 - protocol.pml:239 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][336] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 347, 2997) */
		reached[0][347] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 132: // STATE 338 - protocol.pml:241 - [rreplied[me] = (rreplied[me]|(1<<y))] (0:344:2 - 1)
		IfNotBlocked
		reached[0][338] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<((int)((P0 *)_this)->y)));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: rhelper[((me*2)+y)] = 0(344, 339, 344) */
		reached[0][339] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]);
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = 0;
#ifdef VAR_RANGES
		logval("rhelper[((Agent:me*2)+Agent:y)]", ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 133: // STATE 340 - protocol.pml:243 - [((rreplied[me]==3))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][340] = 1;
		if (!((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])==3)))
			continue;
		/* merge: answered[me] = 1(2997, 341, 2997) */
		reached[0][341] = 1;
		(trpt+1)->bup.oval = ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.answered[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("answered[Agent:me]", ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 345, 2997) */
		reached[0][345] = 1;
		;
		/* merge: .(goto)(2997, 347, 2997) */
		reached[0][347] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 134: // STATE 343 - protocol.pml:243 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][343] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 345, 2997) */
		reached[0][345] = 1;
		;
		/* merge: .(goto)(2997, 347, 2997) */
		reached[0][347] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 135: // STATE 349 - protocol.pml:433 - [((k==CONFIRM))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][349] = 1;
		if (!((((P0 *)_this)->k==2)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 136: // STATE 350 - protocol.pml:418 - [(served[((me*2)+x)])] (357:0:2 - 1)
		IfNotBlocked
		reached[0][350] = 1;
		if (!(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))
			continue;
		/* merge: served[((me*2)+x)] = 0(357, 351, 357) */
		reached[0][351] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(357, 352, 357) */
		reached[0][352] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 137: // STATE 353 - protocol.pml:421 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][353] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(2997, 354, 2997) */
		reached[0][354] = 1;
		(trpt+1)->bup.oval = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2997, 358, 2997) */
		reached[0][358] = 1;
		;
		/* merge: .(goto)(2997, 362, 2997) */
		reached[0][362] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 138: // STATE 356 - protocol.pml:421 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][356] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 358, 2997) */
		reached[0][358] = 1;
		;
		/* merge: .(goto)(2997, 362, 2997) */
		reached[0][362] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 139: // STATE 362 - protocol.pml:424 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][362] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 140: // STATE 360 - protocol.pml:422 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][360] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 362, 2997) */
		reached[0][362] = 1;
		;
		/* merge: .(goto)(2997, 365, 2997) */
		reached[0][365] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 141: // STATE 368 - protocol.pml:477 - [link[((1*6)+me)]?k,x,y] (732:0:4 - 1)
		reached[0][368] = 1;
		if (q_len(now.link[ Index(((1*6)+((int)((P0 *)_this)->me)), 36) ]) == 0) continue;

		XX=1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((P0 *)_this)->k;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->x);
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->y);
		;
		((P0 *)_this)->k = qrecv(now.link[ Index(((1*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, 0);
#ifdef VAR_RANGES
		logval("Agent:k", ((P0 *)_this)->k);
#endif
		;
		((P0 *)_this)->x = qrecv(now.link[ Index(((1*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, 0);
#ifdef VAR_RANGES
		logval("Agent:x", ((int)((P0 *)_this)->x));
#endif
		;
		((P0 *)_this)->y = qrecv(now.link[ Index(((1*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, 1);
#ifdef VAR_RANGES
		logval("Agent:y", ((int)((P0 *)_this)->y));
#endif
		;
		
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[32];
			sprintf(simvals, "%d?", now.link[ Index(((1*6)+((int)((P0 *)_this)->me)), 36) ]);
		sprintf(simtmp, "%d", ((P0 *)_this)->k); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->x)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->y)); strcat(simvals, simtmp);		}
#endif
		;
		/* merge: inq[me] = (inq[me]-1)(0, 369, 732) */
		reached[0][369] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.inq[ Index(((P0 *)_this)->me, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ])-1);
#ifdef VAR_RANGES
		logval("inq[Agent:me]", ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 4; goto P999; /* 1 */
	case 142: // STATE 370 - protocol.pml:429 - [((k==WARN))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][370] = 1;
		if (!((((P0 *)_this)->k==1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 143: // STATE 371 - protocol.pml:131 - [(kf[((me*6)+x)])] (0:0:1 - 1)
		IfNotBlocked
		reached[0][371] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ])))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 144: // STATE 372 - protocol.pml:131 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][372] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 552, 2997) */
		reached[0][552] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 145: // STATE 552 - protocol.pml:195 - [.(goto)] (0:2997:0 - 11)
		IfNotBlocked
		reached[0][552] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 146: // STATE 374 - protocol.pml:133 - [kf[((me*6)+x)] = 1] (0:549:2 - 1)
		IfNotBlocked
		reached[0][374] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = 1;
#ifdef VAR_RANGES
		logval("kf[((Agent:me*6)+Agent:x)]", ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		/* merge: kc[((me*6)+x)] = (y==M_CRASH)(549, 375, 549) */
		reached[0][375] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = (((int)((P0 *)_this)->y)==6);
#ifdef VAR_RANGES
		logval("kc[((Agent:me*6)+Agent:x)]", ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 147: // STATE 376 - protocol.pml:136 - [((((me<2)&&ractive[me])&&!(rinside[me])))] (388:0:1 - 1)
		IfNotBlocked
		reached[0][376] = 1;
		if (!((((((int)((P0 *)_this)->me)<2)&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&& !(((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ])))))
			continue;
		/* merge: j = 0(0, 377, 388) */
		reached[0][377] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 389, 388) */
		reached[0][389] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 148: // STATE 378 - protocol.pml:140 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][378] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 149: // STATE 379 - protocol.pml:142 - [((((rreplied[me]>>j)&1)&&(rhelper[((me*2)+j)]==x)))] (388:0:2 - 1)
		IfNotBlocked
		reached[0][379] = 1;
		if (!((((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->j))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 4) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: rreplied[me] = (rreplied[me]&~((1<<j)))(388, 380, 388) */
		reached[0][380] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])& ~((1<<((int)((P0 *)_this)->j))));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(388, 384, 388) */
		reached[0][384] = 1;
		;
		/* merge: j = (j+1)(388, 385, 388) */
		reached[0][385] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 389, 388) */
		reached[0][389] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 150: // STATE 382 - protocol.pml:144 - [(1)] (388:0:1 - 1)
		IfNotBlocked
		reached[0][382] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(388, 384, 388) */
		reached[0][384] = 1;
		;
		/* merge: j = (j+1)(388, 385, 388) */
		reached[0][385] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 389, 388) */
		reached[0][389] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 151: // STATE 385 - protocol.pml:146 - [j = (j+1)] (0:388:1 - 3)
		IfNotBlocked
		reached[0][385] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 389, 388) */
		reached[0][389] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 152: // STATE 391 - protocol.pml:150 - [(((x>=2)&&(((3&~(rreplied[me]))>>((x/2)-1))&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][391] = 1;
		if (!(((((int)((P0 *)_this)->x)>=2)&&(((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))>>((((int)((P0 *)_this)->x)/2)-1))&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 153: // STATE 392 - protocol.pml:211 - [chi = ( (1) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][392] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (1) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 154: // STATE 393 - protocol.pml:213 - [(1)] (418:0:2 - 1)
		IfNotBlocked
		reached[0][393] = 1;
		if (!(1))
			continue;
		/* merge: rresends[me] = 1(418, 394, 418) */
		reached[0][394] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(418, 398, 418) */
		reached[0][398] = 1;
		;
		/* merge: i = 2(418, 399, 418) */
		reached[0][399] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 419, 418) */
		reached[0][419] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 155: // STATE 396 - protocol.pml:214 - [requested[me] = 1] (0:418:2 - 1)
		IfNotBlocked
		reached[0][396] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(418, 398, 418) */
		reached[0][398] = 1;
		;
		/* merge: i = 2(418, 399, 418) */
		reached[0][399] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 419, 418) */
		reached[0][419] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 156: // STATE 399 - protocol.pml:216 - [i = 2] (0:418:1 - 3)
		IfNotBlocked
		reached[0][399] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 419, 418) */
		reached[0][419] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 157: // STATE 400 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][400] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 158: // STATE 401 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][401] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 159: // STATE 402 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (404:0:0 - 1)
		IfNotBlocked
		reached[0][402] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 403, 404) */
		reached[0][403] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 160: // STATE 404 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (418:0:2 - 1)
		IfNotBlocked
		reached[0][404] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(418, 405, 418) */
		reached[0][405] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(418, 409, 418) */
		reached[0][409] = 1;
		;
		/* merge: .(goto)(418, 414, 418) */
		reached[0][414] = 1;
		;
		/* merge: i = (i+1)(418, 415, 418) */
		reached[0][415] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 419, 418) */
		reached[0][419] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 161: // STATE 407 - protocol.pml:124 - [(1)] (418:0:1 - 1)
		IfNotBlocked
		reached[0][407] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(418, 409, 418) */
		reached[0][409] = 1;
		;
		/* merge: .(goto)(418, 414, 418) */
		reached[0][414] = 1;
		;
		/* merge: i = (i+1)(418, 415, 418) */
		reached[0][415] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 419, 418) */
		reached[0][419] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 162: // STATE 412 - protocol.pml:221 - [(1)] (418:0:1 - 1)
		IfNotBlocked
		reached[0][412] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(418, 414, 418) */
		reached[0][414] = 1;
		;
		/* merge: i = (i+1)(418, 415, 418) */
		reached[0][415] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 419, 418) */
		reached[0][419] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 163: // STATE 415 - protocol.pml:223 - [i = (i+1)] (0:418:1 - 5)
		IfNotBlocked
		reached[0][415] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 419, 418) */
		reached[0][419] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 164: // STATE 423 - protocol.pml:151 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][423] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 425, 2997) */
		reached[0][425] = 1;
		;
		/* merge: .(goto)(2997, 550, 2997) */
		reached[0][550] = 1;
		;
		/* merge: .(goto)(2997, 552, 2997) */
		reached[0][552] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 165: // STATE 426 - protocol.pml:153 - [((me>=2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][426] = 1;
		if (!((((int)((P0 *)_this)->me)>=2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 166: // STATE 427 - protocol.pml:156 - [(((x<2)&&served[((me*2)+x)]))] (434:0:2 - 1)
		IfNotBlocked
		reached[0][427] = 1;
		if (!(((((int)((P0 *)_this)->x)<2)&&((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))
			continue;
		/* merge: served[((me*2)+x)] = 0(434, 428, 434) */
		reached[0][428] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(434, 429, 434) */
		reached[0][429] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 167: // STATE 430 - protocol.pml:160 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (544:0:2 - 1)
		IfNotBlocked
		reached[0][430] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(544, 431, 544) */
		reached[0][431] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(544, 435, 544) */
		reached[0][435] = 1;
		;
		/* merge: .(goto)(544, 439, 544) */
		reached[0][439] = 1;
		;
		/* merge: j = 0(544, 440, 544) */
		reached[0][440] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 168: // STATE 433 - protocol.pml:161 - [(1)] (544:0:1 - 1)
		IfNotBlocked
		reached[0][433] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(544, 435, 544) */
		reached[0][435] = 1;
		;
		/* merge: .(goto)(544, 439, 544) */
		reached[0][439] = 1;
		;
		/* merge: j = 0(544, 440, 544) */
		reached[0][440] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 169: // STATE 437 - protocol.pml:163 - [(1)] (544:0:1 - 1)
		IfNotBlocked
		reached[0][437] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(544, 439, 544) */
		reached[0][439] = 1;
		;
		/* merge: j = 0(544, 440, 544) */
		reached[0][440] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 170: // STATE 440 - protocol.pml:167 - [j = 0] (0:544:1 - 5)
		IfNotBlocked
		reached[0][440] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 171: // STATE 441 - protocol.pml:169 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][441] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 172: // STATE 442 - protocol.pml:171 - [((j==x))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][442] = 1;
		if (!((((int)((P0 *)_this)->j)==((int)((P0 *)_this)->x))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 173: // STATE 443 - protocol.pml:266 - [ex[((me*2)+j)] = 0] (0:544:13 - 1)
		IfNotBlocked
		reached[0][443] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+j)] = 0(544, 444, 544) */
		reached[0][444] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+Agent:j)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+j)] = 0(544, 445, 544) */
		reached[0][445] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+Agent:j)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+j)] = 0(544, 446, 544) */
		reached[0][446] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+j)] = 0(544, 447, 544) */
		reached[0][447] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+Agent:j)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+j)] = 0(544, 448, 544) */
		reached[0][448] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+j)] = 0(544, 449, 544) */
		reached[0][449] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = 0(544, 450, 544) */
		reached[0][450] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = 0(544, 451, 544) */
		reached[0][451] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(544, 452, 544) */
		reached[0][452] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+j)] = 0(544, 453, 544) */
		reached[0][453] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = 0(544, 454, 544) */
		reached[0][454] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(544, 540, 544) */
		reached[0][540] = 1;
		;
		/* merge: j = (j+1)(544, 541, 544) */
		reached[0][541] = 1;
		(trpt+1)->bup.ovals[12] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 14 */
	case 174: // STATE 457 - protocol.pml:173 - [cand[((me*2)+j)] = (cand[((me*2)+j)]&~((1<<x)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][457] = 1;
		(trpt+1)->bup.oval = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])& ~((1<<((int)((P0 *)_this)->x))));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 175: // STATE 458 - protocol.pml:175 - [(((dec[((me*2)+j)]&&hw[((me*2)+j)])&&(winner[((me*2)+j)]==x)))] (537:0:1 - 1)
		IfNotBlocked
		reached[0][458] = 1;
		if (!(((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: hw[((me*2)+j)] = 0(0, 459, 537) */
		reached[0][459] = 1;
		(trpt+1)->bup.oval = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 463, 537) */
		reached[0][463] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 176: // STATE 464 - protocol.pml:179 - [((((ex[((me*2)+j)]&&!(dec[((me*2)+j)]))&&anyb[((me*2)+j)])&&(bbid[((me*2)+j)]==x)))] (533:0:2 - 1)
		IfNotBlocked
		reached[0][464] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))&&((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: bfrom[((me*2)+j)] = 0(533, 465, 533) */
		reached[0][465] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(533, 466, 533) */
		reached[0][466] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 177: // STATE 467 - protocol.pml:183 - [((bsent[((me*2)+j)]&&((cand[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][467] = 1;
		if (!((((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 178: // STATE 468 - protocol.pml:293 - [(broken[me])] (511:0:4 - 1)
		IfNotBlocked
		reached[0][468] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(511, 469, 511) */
		reached[0][469] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(511, 488, 511) */
		reached[0][488] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(511, 490, 511) */
		reached[0][490] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(511, 491, 511) */
		reached[0][491] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(511, 492, 511) */
		reached[0][492] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 179: // STATE 471 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (511:0:4 - 1)
		IfNotBlocked
		reached[0][471] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+j)])) -> (0) : (3) )(511, 472, 511) */
		reached[0][472] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(511, 486, 511) */
		reached[0][486] = 1;
		;
		/* merge: .(goto)(511, 488, 511) */
		reached[0][488] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(511, 490, 511) */
		reached[0][490] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(511, 491, 511) */
		reached[0][491] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(511, 492, 511) */
		reached[0][492] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 180: // STATE 474 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (511:0:4 - 1)
		IfNotBlocked
		reached[0][474] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(511, 475, 511) */
		reached[0][475] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(511, 484, 511) */
		reached[0][484] = 1;
		;
		/* merge: .(goto)(511, 486, 511) */
		reached[0][486] = 1;
		;
		/* merge: .(goto)(511, 488, 511) */
		reached[0][488] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(511, 490, 511) */
		reached[0][490] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(511, 491, 511) */
		reached[0][491] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(511, 492, 511) */
		reached[0][492] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 181: // STATE 476 - protocol.pml:301 - [((hloc[me]!=0))] (511:0:4 - 1)
		IfNotBlocked
		reached[0][476] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(511, 477, 511) */
		reached[0][477] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(511, 484, 511) */
		reached[0][484] = 1;
		;
		/* merge: .(goto)(511, 486, 511) */
		reached[0][486] = 1;
		;
		/* merge: .(goto)(511, 488, 511) */
		reached[0][488] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(511, 490, 511) */
		reached[0][490] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(511, 491, 511) */
		reached[0][491] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(511, 492, 511) */
		reached[0][492] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 182: // STATE 479 - protocol.pml:302 - [cost = 1] (0:511:4 - 1)
		IfNotBlocked
		reached[0][479] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(511, 482, 511) */
		reached[0][482] = 1;
		;
		/* merge: .(goto)(511, 484, 511) */
		reached[0][484] = 1;
		;
		/* merge: .(goto)(511, 486, 511) */
		reached[0][486] = 1;
		;
		/* merge: .(goto)(511, 488, 511) */
		reached[0][488] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(511, 490, 511) */
		reached[0][490] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(511, 491, 511) */
		reached[0][491] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(511, 492, 511) */
		reached[0][492] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 183: // STATE 480 - protocol.pml:302 - [cost = 2] (0:511:4 - 1)
		IfNotBlocked
		reached[0][480] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(511, 482, 511) */
		reached[0][482] = 1;
		;
		/* merge: .(goto)(511, 484, 511) */
		reached[0][484] = 1;
		;
		/* merge: .(goto)(511, 486, 511) */
		reached[0][486] = 1;
		;
		/* merge: .(goto)(511, 488, 511) */
		reached[0][488] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(511, 490, 511) */
		reached[0][490] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(511, 491, 511) */
		reached[0][491] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(511, 492, 511) */
		reached[0][492] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 184: // STATE 490 - protocol.pml:311 - [bsent[((me*2)+j)] = 1] (0:511:3 - 10)
		IfNotBlocked
		reached[0][490] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(511, 491, 511) */
		reached[0][491] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(511, 492, 511) */
		reached[0][492] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 185: // STATE 493 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][493] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 186: // STATE 494 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+j)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][494] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 187: // STATE 495 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (497:0:0 - 1)
		IfNotBlocked
		reached[0][495] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 496, 497) */
		reached[0][496] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 188: // STATE 497 - protocol.pml:122 - [link[((me*6)+i)]!4,j,cost] (511:0:2 - 1)
		IfNotBlocked
		reached[0][497] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->j)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, ((int)((P0 *)_this)->j), ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(511, 498, 511) */
		reached[0][498] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(511, 502, 511) */
		reached[0][502] = 1;
		;
		/* merge: .(goto)(511, 507, 511) */
		reached[0][507] = 1;
		;
		/* merge: i = (i+1)(511, 508, 511) */
		reached[0][508] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 189: // STATE 500 - protocol.pml:124 - [(1)] (511:0:1 - 1)
		IfNotBlocked
		reached[0][500] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(511, 502, 511) */
		reached[0][502] = 1;
		;
		/* merge: .(goto)(511, 507, 511) */
		reached[0][507] = 1;
		;
		/* merge: i = (i+1)(511, 508, 511) */
		reached[0][508] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 190: // STATE 505 - protocol.pml:316 - [(1)] (511:0:1 - 1)
		IfNotBlocked
		reached[0][505] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(511, 507, 511) */
		reached[0][507] = 1;
		;
		/* merge: i = (i+1)(511, 508, 511) */
		reached[0][508] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 191: // STATE 508 - protocol.pml:316 - [i = (i+1)] (0:511:1 - 5)
		IfNotBlocked
		reached[0][508] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 512, 511) */
		reached[0][512] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 192: // STATE 514 - protocol.pml:273 - [ex[((me*2)+j)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][514] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 193: // STATE 515 - protocol.pml:275 - [((dec[((me*2)+j)]||((bfrom[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][515] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 194: // STATE 516 - protocol.pml:275 - [(1)] (544:0:1 - 1)
		IfNotBlocked
		reached[0][516] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(544, 528, 544) */
		reached[0][528] = 1;
		;
		/* merge: .(goto)(544, 534, 544) */
		reached[0][534] = 1;
		;
		/* merge: .(goto)(544, 538, 544) */
		reached[0][538] = 1;
		;
		/* merge: .(goto)(544, 540, 544) */
		reached[0][540] = 1;
		;
		/* merge: j = (j+1)(544, 541, 544) */
		reached[0][541] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 195: // STATE 518 - protocol.pml:277 - [bfrom[((me*2)+j)] = (bfrom[((me*2)+j)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][518] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 196: // STATE 519 - protocol.pml:280 - [(((!(anyb[((me*2)+j)])||(cost<bcost[((me*2)+j)]))||((cost==bcost[((me*2)+j)])&&(me<bbid[((me*2)+j)]))))] (544:0:4 - 1)
		IfNotBlocked
		reached[0][519] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+j)] = 1(544, 520, 544) */
		reached[0][520] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = cost(544, 521, 544) */
		reached[0][521] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = me(544, 522, 544) */
		reached[0][522] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(544, 526, 544) */
		reached[0][526] = 1;
		;
		/* merge: .(goto)(544, 528, 544) */
		reached[0][528] = 1;
		;
		/* merge: .(goto)(544, 534, 544) */
		reached[0][534] = 1;
		;
		/* merge: .(goto)(544, 538, 544) */
		reached[0][538] = 1;
		;
		/* merge: .(goto)(544, 540, 544) */
		reached[0][540] = 1;
		;
		/* merge: j = (j+1)(544, 541, 544) */
		reached[0][541] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 10 */
	case 197: // STATE 524 - protocol.pml:284 - [(1)] (544:0:1 - 1)
		IfNotBlocked
		reached[0][524] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(544, 526, 544) */
		reached[0][526] = 1;
		;
		/* merge: .(goto)(544, 528, 544) */
		reached[0][528] = 1;
		;
		/* merge: .(goto)(544, 534, 544) */
		reached[0][534] = 1;
		;
		/* merge: .(goto)(544, 538, 544) */
		reached[0][538] = 1;
		;
		/* merge: .(goto)(544, 540, 544) */
		reached[0][540] = 1;
		;
		/* merge: j = (j+1)(544, 541, 544) */
		reached[0][541] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 198: // STATE 532 - protocol.pml:184 - [(1)] (544:0:1 - 1)
		IfNotBlocked
		reached[0][532] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(544, 534, 544) */
		reached[0][534] = 1;
		;
		/* merge: .(goto)(544, 538, 544) */
		reached[0][538] = 1;
		;
		/* merge: .(goto)(544, 540, 544) */
		reached[0][540] = 1;
		;
		/* merge: j = (j+1)(544, 541, 544) */
		reached[0][541] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 199: // STATE 536 - protocol.pml:186 - [(1)] (544:0:1 - 1)
		IfNotBlocked
		reached[0][536] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(544, 538, 544) */
		reached[0][538] = 1;
		;
		/* merge: .(goto)(544, 540, 544) */
		reached[0][540] = 1;
		;
		/* merge: j = (j+1)(544, 541, 544) */
		reached[0][541] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 200: // STATE 541 - protocol.pml:189 - [j = (j+1)] (0:544:1 - 11)
		IfNotBlocked
		reached[0][541] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 545, 544) */
		reached[0][545] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 201: // STATE 548 - protocol.pml:192 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][548] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 550, 2997) */
		reached[0][550] = 1;
		;
		/* merge: .(goto)(2997, 552, 2997) */
		reached[0][552] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 202: // STATE 731 - protocol.pml:435 - [.(goto)] (0:2997:0 - 5)
		IfNotBlocked
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 203: // STATE 554 - protocol.pml:430 - [((k==REQ))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][554] = 1;
		if (!((((P0 *)_this)->k==5)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 204: // STATE 555 - protocol.pml:325 - [((broken[me]||(((x>>((me/2)-1))&1)==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][555] = 1;
		if (!((((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])||(((((int)((P0 *)_this)->x)>>((((int)((P0 *)_this)->me)/2)-1))&1)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 205: // STATE 558 - protocol.pml:328 - [((((ex[((me*2)+1)]&&dec[((me*2)+1)])&&hw[((me*2)+1)])&&(y==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][558] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))&&(((int)((P0 *)_this)->y)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 206: // STATE 560 - protocol.pml:329 - [((ex[((me*2)+1)]&&dec[((me*2)+1)]))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][560] = 1;
		if (!((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 207: // STATE 561 - protocol.pml:266 - [ex[((me*2)+1)] = 0] (0:660:13 - 1)
		IfNotBlocked
		reached[0][561] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+1)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+1)] = 0(660, 562, 660) */
		reached[0][562] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+1)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+1)] = 0(660, 563, 660) */
		reached[0][563] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+1)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+1)] = 0(660, 564, 660) */
		reached[0][564] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+1)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+1)] = 0(660, 565, 660) */
		reached[0][565] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+1)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+1)] = 0(660, 566, 660) */
		reached[0][566] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+1)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+1)] = 0(660, 567, 660) */
		reached[0][567] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+1)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+1)] = 0(660, 568, 660) */
		reached[0][568] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+1)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+1)] = 0(660, 569, 660) */
		reached[0][569] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+1)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+1)] = 0(660, 570, 660) */
		reached[0][570] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+1)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+1)] = 0(660, 571, 660) */
		reached[0][571] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+1)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+1)] = 0(660, 572, 660) */
		reached[0][572] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+1)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: .(goto)(660, 577, 660) */
		reached[0][577] = 1;
		;
		/* merge: ex[((me*2)+1)] = 1(660, 578, 660) */
		reached[0][578] = 1;
		(trpt+1)->bup.ovals[12] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+1)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 13 */
	case 208: // STATE 575 - protocol.pml:330 - [(1)] (660:0:1 - 1)
		IfNotBlocked
		reached[0][575] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(660, 577, 660) */
		reached[0][577] = 1;
		;
		/* merge: ex[((me*2)+1)] = 1(660, 578, 660) */
		reached[0][578] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+1)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 209: // STATE 578 - protocol.pml:332 - [ex[((me*2)+1)] = 1] (0:660:1 - 3)
		IfNotBlocked
		reached[0][578] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+1)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 210: // STATE 579 - protocol.pml:334 - [(bsent[((me*2)+1)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][579] = 1;
		if (!(((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 211: // STATE 582 - protocol.pml:336 - [hreq[((me*2)+1)] = 1] (0:594:2 - 1)
		IfNotBlocked
		reached[0][582] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+1)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: i = 2(594, 583, 594) */
		reached[0][583] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 595, 594) */
		reached[0][595] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 212: // STATE 584 - protocol.pml:339 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][584] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 213: // STATE 585 - protocol.pml:340 - [((((i>=2)&&(((i/2)-1)==((me/2)-1)))&&!(kf[((me*6)+i)])))] (594:0:2 - 1)
		IfNotBlocked
		reached[0][585] = 1;
		if (!((((((int)((P0 *)_this)->i)>=2)&&(((((int)((P0 *)_this)->i)/2)-1)==((((int)((P0 *)_this)->me)/2)-1)))&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		/* merge: cand[((me*2)+1)] = (cand[((me*2)+1)]|(1<<i))(594, 586, 594) */
		reached[0][586] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])|(1<<((int)((P0 *)_this)->i)));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+1)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: .(goto)(594, 590, 594) */
		reached[0][590] = 1;
		;
		/* merge: i = (i+1)(594, 591, 594) */
		reached[0][591] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 595, 594) */
		reached[0][595] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 214: // STATE 588 - protocol.pml:341 - [(1)] (594:0:1 - 1)
		IfNotBlocked
		reached[0][588] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(594, 590, 594) */
		reached[0][590] = 1;
		;
		/* merge: i = (i+1)(594, 591, 594) */
		reached[0][591] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 595, 594) */
		reached[0][595] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 215: // STATE 591 - protocol.pml:342 - [i = (i+1)] (0:594:1 - 3)
		IfNotBlocked
		reached[0][591] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 595, 594) */
		reached[0][595] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 216: // STATE 597 - protocol.pml:293 - [(broken[me])] (640:0:4 - 1)
		IfNotBlocked
		reached[0][597] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(640, 598, 640) */
		reached[0][598] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(640, 617, 640) */
		reached[0][617] = 1;
		;
		/* merge: bsent[((me*2)+1)] = 1(640, 619, 640) */
		reached[0][619] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+1)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+1)] = (cost==0)(640, 620, 640) */
		reached[0][620] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+1)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: i = 2(640, 621, 640) */
		reached[0][621] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 217: // STATE 600 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (640:0:4 - 1)
		IfNotBlocked
		reached[0][600] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+1)])) -> (0) : (3) )(640, 601, 640) */
		reached[0][601] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(640, 615, 640) */
		reached[0][615] = 1;
		;
		/* merge: .(goto)(640, 617, 640) */
		reached[0][617] = 1;
		;
		/* merge: bsent[((me*2)+1)] = 1(640, 619, 640) */
		reached[0][619] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+1)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+1)] = (cost==0)(640, 620, 640) */
		reached[0][620] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+1)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: i = 2(640, 621, 640) */
		reached[0][621] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 218: // STATE 603 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (640:0:4 - 1)
		IfNotBlocked
		reached[0][603] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(640, 604, 640) */
		reached[0][604] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(640, 613, 640) */
		reached[0][613] = 1;
		;
		/* merge: .(goto)(640, 615, 640) */
		reached[0][615] = 1;
		;
		/* merge: .(goto)(640, 617, 640) */
		reached[0][617] = 1;
		;
		/* merge: bsent[((me*2)+1)] = 1(640, 619, 640) */
		reached[0][619] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+1)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+1)] = (cost==0)(640, 620, 640) */
		reached[0][620] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+1)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: i = 2(640, 621, 640) */
		reached[0][621] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 219: // STATE 605 - protocol.pml:301 - [((hloc[me]!=0))] (640:0:4 - 1)
		IfNotBlocked
		reached[0][605] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(640, 606, 640) */
		reached[0][606] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(640, 613, 640) */
		reached[0][613] = 1;
		;
		/* merge: .(goto)(640, 615, 640) */
		reached[0][615] = 1;
		;
		/* merge: .(goto)(640, 617, 640) */
		reached[0][617] = 1;
		;
		/* merge: bsent[((me*2)+1)] = 1(640, 619, 640) */
		reached[0][619] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+1)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+1)] = (cost==0)(640, 620, 640) */
		reached[0][620] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+1)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: i = 2(640, 621, 640) */
		reached[0][621] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 220: // STATE 608 - protocol.pml:302 - [cost = 1] (0:640:4 - 1)
		IfNotBlocked
		reached[0][608] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(640, 611, 640) */
		reached[0][611] = 1;
		;
		/* merge: .(goto)(640, 613, 640) */
		reached[0][613] = 1;
		;
		/* merge: .(goto)(640, 615, 640) */
		reached[0][615] = 1;
		;
		/* merge: .(goto)(640, 617, 640) */
		reached[0][617] = 1;
		;
		/* merge: bsent[((me*2)+1)] = 1(640, 619, 640) */
		reached[0][619] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+1)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+1)] = (cost==0)(640, 620, 640) */
		reached[0][620] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+1)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: i = 2(640, 621, 640) */
		reached[0][621] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 221: // STATE 609 - protocol.pml:302 - [cost = 2] (0:640:4 - 1)
		IfNotBlocked
		reached[0][609] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(640, 611, 640) */
		reached[0][611] = 1;
		;
		/* merge: .(goto)(640, 613, 640) */
		reached[0][613] = 1;
		;
		/* merge: .(goto)(640, 615, 640) */
		reached[0][615] = 1;
		;
		/* merge: .(goto)(640, 617, 640) */
		reached[0][617] = 1;
		;
		/* merge: bsent[((me*2)+1)] = 1(640, 619, 640) */
		reached[0][619] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+1)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+1)] = (cost==0)(640, 620, 640) */
		reached[0][620] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+1)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: i = 2(640, 621, 640) */
		reached[0][621] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 222: // STATE 619 - protocol.pml:311 - [bsent[((me*2)+1)] = 1] (0:640:3 - 10)
		IfNotBlocked
		reached[0][619] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+1)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+1)] = (cost==0)(640, 620, 640) */
		reached[0][620] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+1)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: i = 2(640, 621, 640) */
		reached[0][621] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 223: // STATE 622 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][622] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 224: // STATE 623 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+1)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][623] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 225: // STATE 624 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (626:0:0 - 1)
		IfNotBlocked
		reached[0][624] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 625, 626) */
		reached[0][625] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 226: // STATE 626 - protocol.pml:122 - [link[((me*6)+i)]!4,1,cost] (640:0:2 - 1)
		IfNotBlocked
		reached[0][626] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 1); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, 1, ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(640, 627, 640) */
		reached[0][627] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(640, 631, 640) */
		reached[0][631] = 1;
		;
		/* merge: .(goto)(640, 636, 640) */
		reached[0][636] = 1;
		;
		/* merge: i = (i+1)(640, 637, 640) */
		reached[0][637] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 227: // STATE 629 - protocol.pml:124 - [(1)] (640:0:1 - 1)
		IfNotBlocked
		reached[0][629] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(640, 631, 640) */
		reached[0][631] = 1;
		;
		/* merge: .(goto)(640, 636, 640) */
		reached[0][636] = 1;
		;
		/* merge: i = (i+1)(640, 637, 640) */
		reached[0][637] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 228: // STATE 634 - protocol.pml:316 - [(1)] (640:0:1 - 1)
		IfNotBlocked
		reached[0][634] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(640, 636, 640) */
		reached[0][636] = 1;
		;
		/* merge: i = (i+1)(640, 637, 640) */
		reached[0][637] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 229: // STATE 637 - protocol.pml:316 - [i = (i+1)] (0:640:1 - 5)
		IfNotBlocked
		reached[0][637] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 641, 640) */
		reached[0][641] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 230: // STATE 643 - protocol.pml:273 - [ex[((me*2)+1)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][643] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+1)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 231: // STATE 644 - protocol.pml:275 - [((dec[((me*2)+1)]||((bfrom[((me*2)+1)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][644] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 232: // STATE 647 - protocol.pml:277 - [bfrom[((me*2)+1)] = (bfrom[((me*2)+1)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][647] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+1)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 233: // STATE 648 - protocol.pml:280 - [(((!(anyb[((me*2)+1)])||(cost<bcost[((me*2)+1)]))||((cost==bcost[((me*2)+1)])&&(me<bbid[((me*2)+1)]))))] (664:0:3 - 1)
		IfNotBlocked
		reached[0][648] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+1)] = 1(664, 649, 664) */
		reached[0][649] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+1)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+1)] = cost(664, 650, 664) */
		reached[0][650] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+1), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+1)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+1)] = me(664, 651, 664) */
		reached[0][651] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+1), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+1)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 655, 664) */
		reached[0][655] = 1;
		;
		/* merge: .(goto)(0, 657, 664) */
		reached[0][657] = 1;
		;
		/* merge: .(goto)(0, 661, 664) */
		reached[0][661] = 1;
		;
		/* merge: .(goto)(0, 663, 664) */
		reached[0][663] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 234: // STATE 664 - protocol.pml:348 - [(1)] (2997:0:0 - 11)
		IfNotBlocked
		reached[0][664] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 235: // STATE 666 - protocol.pml:431 - [((k==BID))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][666] = 1;
		if (!((((P0 *)_this)->k==4)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 236: // STATE 667 - protocol.pml:273 - [ex[((me*2)+x)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][667] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:x)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 237: // STATE 668 - protocol.pml:275 - [((dec[((me*2)+x)]||((bfrom[((me*2)+x)]>>1)&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][668] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])>>1)&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 238: // STATE 669 - protocol.pml:275 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][669] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 681, 2997) */
		reached[0][681] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 239: // STATE 681 - protocol.pml:287 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][681] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 240: // STATE 671 - protocol.pml:277 - [bfrom[((me*2)+x)] = (bfrom[((me*2)+x)]|(1<<1))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][671] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])|(1<<1));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:x)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 241: // STATE 672 - protocol.pml:280 - [(((!(anyb[((me*2)+x)])||(y<bcost[((me*2)+x)]))||((y==bcost[((me*2)+x)])&&(1<bbid[((me*2)+x)]))))] (2997:0:3 - 1)
		IfNotBlocked
		reached[0][672] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))||(((int)((P0 *)_this)->y)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))||((((int)((P0 *)_this)->y)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))&&(1<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+x)] = 1(2997, 673, 2997) */
		reached[0][673] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:x)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+x)] = y(2997, 674, 2997) */
		reached[0][674] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = ((int)((P0 *)_this)->y);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:x)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+x)] = 1(2997, 675, 2997) */
		reached[0][675] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:x)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 679, 2997) */
		reached[0][679] = 1;
		;
		/* merge: .(goto)(2997, 681, 2997) */
		reached[0][681] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 242: // STATE 677 - protocol.pml:284 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][677] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 679, 2997) */
		reached[0][679] = 1;
		;
		/* merge: .(goto)(2997, 681, 2997) */
		reached[0][681] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 243: // STATE 683 - protocol.pml:432 - [((k==REPLY))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][683] = 1;
		if (!((((P0 *)_this)->k==3)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 244: // STATE 684 - protocol.pml:231 - [(kf[((me*6)+1)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][684] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 245: // STATE 685 - protocol.pml:231 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][685] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 713, 2997) */
		reached[0][713] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 246: // STATE 713 - protocol.pml:245 - [.(goto)] (0:2997:0 - 10)
		IfNotBlocked
		reached[0][713] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 247: // STATE 686 - protocol.pml:232 - [((!(ractive[me])||(((rreplied[me]>>y)&1)&&(rhelper[((me*2)+y)]!=1))))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][686] = 1;
		if (!(( !(((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))||(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ])!=1)))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 248: // STATE 687 - protocol.pml:236 - [((ractive[me]&&rinside[me]))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][687] = 1;
		if (!((((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ])&&((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ]))))
			continue;
		/* merge: rextra[me] = (rextra[me]|(1<<1))(2997, 688, 2997) */
		reached[0][688] = 1;
		(trpt+1)->bup.oval = ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<1));
#ifdef VAR_RANGES
		logval("rextra[Agent:me]", ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 700, 2997) */
		reached[0][700] = 1;
		;
		/* merge: .(goto)(2997, 713, 2997) */
		reached[0][713] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 249: // STATE 690 - protocol.pml:120 - [(!(kc[((me*6)+1)]))] (692:0:0 - 1)
		IfNotBlocked
		reached[0][690] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+1)]))(0, 691, 692) */
		reached[0][691] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ])), "(!q_full(link[((me*6)+1)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 250: // STATE 692 - protocol.pml:122 - [link[((me*6)+1)]!2,me,0] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][692] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]);
		sprintf(simtmp, "%d", 2); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->me)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ], 0, 2, ((int)((P0 *)_this)->me), 0, 3);
		/* merge: inq[1] = (inq[1]+1)(2997, 693, 2997) */
		reached[0][693] = 1;
		(trpt+1)->bup.oval = ((int)now.inq[1]);
		now.inq[1] = (((int)now.inq[1])+1);
#ifdef VAR_RANGES
		logval("inq[1]", ((int)now.inq[1]));
#endif
		;
		/* merge: .(goto)(2997, 697, 2997) */
		reached[0][697] = 1;
		;
		/* merge: .(goto)(2997, 700, 2997) */
		reached[0][700] = 1;
		;
		/* merge: .(goto)(2997, 713, 2997) */
		reached[0][713] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 251: // STATE 695 - protocol.pml:124 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][695] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 697, 2997) */
		reached[0][697] = 1;
		;
		/* merge: .(goto)(2997, 700, 2997) */
		reached[0][700] = 1;
		;
		/* merge: .(goto)(2997, 713, 2997) */
		reached[0][713] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 252: // STATE 701 - protocol.pml:239 - [(((rreplied[me]>>y)&1))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][701] = 1;
		if (!(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 253: // STATE 702 - protocol.pml:239 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][702] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 713, 2997) */
		reached[0][713] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 254: // STATE 704 - protocol.pml:241 - [rreplied[me] = (rreplied[me]|(1<<y))] (0:710:2 - 1)
		IfNotBlocked
		reached[0][704] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<((int)((P0 *)_this)->y)));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: rhelper[((me*2)+y)] = 1(710, 705, 710) */
		reached[0][705] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]);
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = 1;
#ifdef VAR_RANGES
		logval("rhelper[((Agent:me*2)+Agent:y)]", ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 255: // STATE 706 - protocol.pml:243 - [((rreplied[me]==3))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][706] = 1;
		if (!((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])==3)))
			continue;
		/* merge: answered[me] = 1(2997, 707, 2997) */
		reached[0][707] = 1;
		(trpt+1)->bup.oval = ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.answered[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("answered[Agent:me]", ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 711, 2997) */
		reached[0][711] = 1;
		;
		/* merge: .(goto)(2997, 713, 2997) */
		reached[0][713] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 256: // STATE 709 - protocol.pml:243 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][709] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 711, 2997) */
		reached[0][711] = 1;
		;
		/* merge: .(goto)(2997, 713, 2997) */
		reached[0][713] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 257: // STATE 715 - protocol.pml:433 - [((k==CONFIRM))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][715] = 1;
		if (!((((P0 *)_this)->k==2)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 258: // STATE 716 - protocol.pml:418 - [(served[((me*2)+x)])] (723:0:2 - 1)
		IfNotBlocked
		reached[0][716] = 1;
		if (!(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))
			continue;
		/* merge: served[((me*2)+x)] = 0(723, 717, 723) */
		reached[0][717] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(723, 718, 723) */
		reached[0][718] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 259: // STATE 719 - protocol.pml:421 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][719] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(2997, 720, 2997) */
		reached[0][720] = 1;
		(trpt+1)->bup.oval = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2997, 724, 2997) */
		reached[0][724] = 1;
		;
		/* merge: .(goto)(2997, 728, 2997) */
		reached[0][728] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 260: // STATE 722 - protocol.pml:421 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][722] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 724, 2997) */
		reached[0][724] = 1;
		;
		/* merge: .(goto)(2997, 728, 2997) */
		reached[0][728] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 261: // STATE 728 - protocol.pml:424 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][728] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 262: // STATE 726 - protocol.pml:422 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][726] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 728, 2997) */
		reached[0][728] = 1;
		;
		/* merge: .(goto)(2997, 731, 2997) */
		reached[0][731] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 263: // STATE 734 - protocol.pml:478 - [link[((2*6)+me)]?k,x,y] (1098:0:4 - 1)
		reached[0][734] = 1;
		if (q_len(now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ]) == 0) continue;

		XX=1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((P0 *)_this)->k;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->x);
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->y);
		;
		((P0 *)_this)->k = qrecv(now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, 0);
#ifdef VAR_RANGES
		logval("Agent:k", ((P0 *)_this)->k);
#endif
		;
		((P0 *)_this)->x = qrecv(now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, 0);
#ifdef VAR_RANGES
		logval("Agent:x", ((int)((P0 *)_this)->x));
#endif
		;
		((P0 *)_this)->y = qrecv(now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, 1);
#ifdef VAR_RANGES
		logval("Agent:y", ((int)((P0 *)_this)->y));
#endif
		;
		
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[32];
			sprintf(simvals, "%d?", now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ]);
		sprintf(simtmp, "%d", ((P0 *)_this)->k); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->x)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->y)); strcat(simvals, simtmp);		}
#endif
		;
		/* merge: inq[me] = (inq[me]-1)(0, 735, 1098) */
		reached[0][735] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.inq[ Index(((P0 *)_this)->me, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ])-1);
#ifdef VAR_RANGES
		logval("inq[Agent:me]", ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 4; goto P999; /* 1 */
	case 264: // STATE 736 - protocol.pml:429 - [((k==WARN))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][736] = 1;
		if (!((((P0 *)_this)->k==1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 265: // STATE 737 - protocol.pml:131 - [(kf[((me*6)+x)])] (0:0:1 - 1)
		IfNotBlocked
		reached[0][737] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ])))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 266: // STATE 738 - protocol.pml:131 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][738] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 918, 2997) */
		reached[0][918] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 267: // STATE 918 - protocol.pml:195 - [.(goto)] (0:2997:0 - 11)
		IfNotBlocked
		reached[0][918] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 268: // STATE 740 - protocol.pml:133 - [kf[((me*6)+x)] = 1] (0:915:2 - 1)
		IfNotBlocked
		reached[0][740] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = 1;
#ifdef VAR_RANGES
		logval("kf[((Agent:me*6)+Agent:x)]", ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		/* merge: kc[((me*6)+x)] = (y==M_CRASH)(915, 741, 915) */
		reached[0][741] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = (((int)((P0 *)_this)->y)==6);
#ifdef VAR_RANGES
		logval("kc[((Agent:me*6)+Agent:x)]", ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 269: // STATE 742 - protocol.pml:136 - [((((me<2)&&ractive[me])&&!(rinside[me])))] (754:0:1 - 1)
		IfNotBlocked
		reached[0][742] = 1;
		if (!((((((int)((P0 *)_this)->me)<2)&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&& !(((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ])))))
			continue;
		/* merge: j = 0(0, 743, 754) */
		reached[0][743] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 755, 754) */
		reached[0][755] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 270: // STATE 744 - protocol.pml:140 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][744] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 271: // STATE 745 - protocol.pml:142 - [((((rreplied[me]>>j)&1)&&(rhelper[((me*2)+j)]==x)))] (754:0:2 - 1)
		IfNotBlocked
		reached[0][745] = 1;
		if (!((((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->j))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 4) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: rreplied[me] = (rreplied[me]&~((1<<j)))(754, 746, 754) */
		reached[0][746] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])& ~((1<<((int)((P0 *)_this)->j))));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(754, 750, 754) */
		reached[0][750] = 1;
		;
		/* merge: j = (j+1)(754, 751, 754) */
		reached[0][751] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 755, 754) */
		reached[0][755] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 272: // STATE 748 - protocol.pml:144 - [(1)] (754:0:1 - 1)
		IfNotBlocked
		reached[0][748] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(754, 750, 754) */
		reached[0][750] = 1;
		;
		/* merge: j = (j+1)(754, 751, 754) */
		reached[0][751] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 755, 754) */
		reached[0][755] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 273: // STATE 751 - protocol.pml:146 - [j = (j+1)] (0:754:1 - 3)
		IfNotBlocked
		reached[0][751] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 755, 754) */
		reached[0][755] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 274: // STATE 757 - protocol.pml:150 - [(((x>=2)&&(((3&~(rreplied[me]))>>((x/2)-1))&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][757] = 1;
		if (!(((((int)((P0 *)_this)->x)>=2)&&(((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))>>((((int)((P0 *)_this)->x)/2)-1))&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 275: // STATE 758 - protocol.pml:211 - [chi = ( (1) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][758] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (1) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 276: // STATE 759 - protocol.pml:213 - [(1)] (784:0:2 - 1)
		IfNotBlocked
		reached[0][759] = 1;
		if (!(1))
			continue;
		/* merge: rresends[me] = 1(784, 760, 784) */
		reached[0][760] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(784, 764, 784) */
		reached[0][764] = 1;
		;
		/* merge: i = 2(784, 765, 784) */
		reached[0][765] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 785, 784) */
		reached[0][785] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 277: // STATE 762 - protocol.pml:214 - [requested[me] = 1] (0:784:2 - 1)
		IfNotBlocked
		reached[0][762] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(784, 764, 784) */
		reached[0][764] = 1;
		;
		/* merge: i = 2(784, 765, 784) */
		reached[0][765] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 785, 784) */
		reached[0][785] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 278: // STATE 765 - protocol.pml:216 - [i = 2] (0:784:1 - 3)
		IfNotBlocked
		reached[0][765] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 785, 784) */
		reached[0][785] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 279: // STATE 766 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][766] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 280: // STATE 767 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][767] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 281: // STATE 768 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (770:0:0 - 1)
		IfNotBlocked
		reached[0][768] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 769, 770) */
		reached[0][769] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 282: // STATE 770 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (784:0:2 - 1)
		IfNotBlocked
		reached[0][770] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(784, 771, 784) */
		reached[0][771] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(784, 775, 784) */
		reached[0][775] = 1;
		;
		/* merge: .(goto)(784, 780, 784) */
		reached[0][780] = 1;
		;
		/* merge: i = (i+1)(784, 781, 784) */
		reached[0][781] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 785, 784) */
		reached[0][785] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 283: // STATE 773 - protocol.pml:124 - [(1)] (784:0:1 - 1)
		IfNotBlocked
		reached[0][773] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(784, 775, 784) */
		reached[0][775] = 1;
		;
		/* merge: .(goto)(784, 780, 784) */
		reached[0][780] = 1;
		;
		/* merge: i = (i+1)(784, 781, 784) */
		reached[0][781] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 785, 784) */
		reached[0][785] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 284: // STATE 778 - protocol.pml:221 - [(1)] (784:0:1 - 1)
		IfNotBlocked
		reached[0][778] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(784, 780, 784) */
		reached[0][780] = 1;
		;
		/* merge: i = (i+1)(784, 781, 784) */
		reached[0][781] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 785, 784) */
		reached[0][785] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 285: // STATE 781 - protocol.pml:223 - [i = (i+1)] (0:784:1 - 5)
		IfNotBlocked
		reached[0][781] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 785, 784) */
		reached[0][785] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 286: // STATE 789 - protocol.pml:151 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][789] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 791, 2997) */
		reached[0][791] = 1;
		;
		/* merge: .(goto)(2997, 916, 2997) */
		reached[0][916] = 1;
		;
		/* merge: .(goto)(2997, 918, 2997) */
		reached[0][918] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 287: // STATE 792 - protocol.pml:153 - [((me>=2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][792] = 1;
		if (!((((int)((P0 *)_this)->me)>=2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 288: // STATE 793 - protocol.pml:156 - [(((x<2)&&served[((me*2)+x)]))] (800:0:2 - 1)
		IfNotBlocked
		reached[0][793] = 1;
		if (!(((((int)((P0 *)_this)->x)<2)&&((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))
			continue;
		/* merge: served[((me*2)+x)] = 0(800, 794, 800) */
		reached[0][794] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(800, 795, 800) */
		reached[0][795] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 289: // STATE 796 - protocol.pml:160 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (910:0:2 - 1)
		IfNotBlocked
		reached[0][796] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(910, 797, 910) */
		reached[0][797] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(910, 801, 910) */
		reached[0][801] = 1;
		;
		/* merge: .(goto)(910, 805, 910) */
		reached[0][805] = 1;
		;
		/* merge: j = 0(910, 806, 910) */
		reached[0][806] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 290: // STATE 799 - protocol.pml:161 - [(1)] (910:0:1 - 1)
		IfNotBlocked
		reached[0][799] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(910, 801, 910) */
		reached[0][801] = 1;
		;
		/* merge: .(goto)(910, 805, 910) */
		reached[0][805] = 1;
		;
		/* merge: j = 0(910, 806, 910) */
		reached[0][806] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 291: // STATE 803 - protocol.pml:163 - [(1)] (910:0:1 - 1)
		IfNotBlocked
		reached[0][803] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(910, 805, 910) */
		reached[0][805] = 1;
		;
		/* merge: j = 0(910, 806, 910) */
		reached[0][806] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 292: // STATE 806 - protocol.pml:167 - [j = 0] (0:910:1 - 5)
		IfNotBlocked
		reached[0][806] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 293: // STATE 807 - protocol.pml:169 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][807] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 294: // STATE 808 - protocol.pml:171 - [((j==x))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][808] = 1;
		if (!((((int)((P0 *)_this)->j)==((int)((P0 *)_this)->x))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 295: // STATE 809 - protocol.pml:266 - [ex[((me*2)+j)] = 0] (0:910:13 - 1)
		IfNotBlocked
		reached[0][809] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+j)] = 0(910, 810, 910) */
		reached[0][810] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+Agent:j)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+j)] = 0(910, 811, 910) */
		reached[0][811] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+Agent:j)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+j)] = 0(910, 812, 910) */
		reached[0][812] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+j)] = 0(910, 813, 910) */
		reached[0][813] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+Agent:j)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+j)] = 0(910, 814, 910) */
		reached[0][814] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+j)] = 0(910, 815, 910) */
		reached[0][815] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = 0(910, 816, 910) */
		reached[0][816] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = 0(910, 817, 910) */
		reached[0][817] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(910, 818, 910) */
		reached[0][818] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+j)] = 0(910, 819, 910) */
		reached[0][819] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = 0(910, 820, 910) */
		reached[0][820] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(910, 906, 910) */
		reached[0][906] = 1;
		;
		/* merge: j = (j+1)(910, 907, 910) */
		reached[0][907] = 1;
		(trpt+1)->bup.ovals[12] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 14 */
	case 296: // STATE 823 - protocol.pml:173 - [cand[((me*2)+j)] = (cand[((me*2)+j)]&~((1<<x)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][823] = 1;
		(trpt+1)->bup.oval = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])& ~((1<<((int)((P0 *)_this)->x))));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 297: // STATE 824 - protocol.pml:175 - [(((dec[((me*2)+j)]&&hw[((me*2)+j)])&&(winner[((me*2)+j)]==x)))] (903:0:1 - 1)
		IfNotBlocked
		reached[0][824] = 1;
		if (!(((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: hw[((me*2)+j)] = 0(0, 825, 903) */
		reached[0][825] = 1;
		(trpt+1)->bup.oval = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 829, 903) */
		reached[0][829] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 298: // STATE 830 - protocol.pml:179 - [((((ex[((me*2)+j)]&&!(dec[((me*2)+j)]))&&anyb[((me*2)+j)])&&(bbid[((me*2)+j)]==x)))] (899:0:2 - 1)
		IfNotBlocked
		reached[0][830] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))&&((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: bfrom[((me*2)+j)] = 0(899, 831, 899) */
		reached[0][831] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(899, 832, 899) */
		reached[0][832] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 299: // STATE 833 - protocol.pml:183 - [((bsent[((me*2)+j)]&&((cand[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][833] = 1;
		if (!((((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 300: // STATE 834 - protocol.pml:293 - [(broken[me])] (877:0:4 - 1)
		IfNotBlocked
		reached[0][834] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(877, 835, 877) */
		reached[0][835] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(877, 854, 877) */
		reached[0][854] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(877, 856, 877) */
		reached[0][856] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(877, 857, 877) */
		reached[0][857] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(877, 858, 877) */
		reached[0][858] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 301: // STATE 837 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (877:0:4 - 1)
		IfNotBlocked
		reached[0][837] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+j)])) -> (0) : (3) )(877, 838, 877) */
		reached[0][838] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(877, 852, 877) */
		reached[0][852] = 1;
		;
		/* merge: .(goto)(877, 854, 877) */
		reached[0][854] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(877, 856, 877) */
		reached[0][856] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(877, 857, 877) */
		reached[0][857] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(877, 858, 877) */
		reached[0][858] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 302: // STATE 840 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (877:0:4 - 1)
		IfNotBlocked
		reached[0][840] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(877, 841, 877) */
		reached[0][841] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(877, 850, 877) */
		reached[0][850] = 1;
		;
		/* merge: .(goto)(877, 852, 877) */
		reached[0][852] = 1;
		;
		/* merge: .(goto)(877, 854, 877) */
		reached[0][854] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(877, 856, 877) */
		reached[0][856] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(877, 857, 877) */
		reached[0][857] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(877, 858, 877) */
		reached[0][858] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 303: // STATE 842 - protocol.pml:301 - [((hloc[me]!=0))] (877:0:4 - 1)
		IfNotBlocked
		reached[0][842] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(877, 843, 877) */
		reached[0][843] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(877, 850, 877) */
		reached[0][850] = 1;
		;
		/* merge: .(goto)(877, 852, 877) */
		reached[0][852] = 1;
		;
		/* merge: .(goto)(877, 854, 877) */
		reached[0][854] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(877, 856, 877) */
		reached[0][856] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(877, 857, 877) */
		reached[0][857] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(877, 858, 877) */
		reached[0][858] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 304: // STATE 845 - protocol.pml:302 - [cost = 1] (0:877:4 - 1)
		IfNotBlocked
		reached[0][845] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(877, 848, 877) */
		reached[0][848] = 1;
		;
		/* merge: .(goto)(877, 850, 877) */
		reached[0][850] = 1;
		;
		/* merge: .(goto)(877, 852, 877) */
		reached[0][852] = 1;
		;
		/* merge: .(goto)(877, 854, 877) */
		reached[0][854] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(877, 856, 877) */
		reached[0][856] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(877, 857, 877) */
		reached[0][857] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(877, 858, 877) */
		reached[0][858] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 305: // STATE 846 - protocol.pml:302 - [cost = 2] (0:877:4 - 1)
		IfNotBlocked
		reached[0][846] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(877, 848, 877) */
		reached[0][848] = 1;
		;
		/* merge: .(goto)(877, 850, 877) */
		reached[0][850] = 1;
		;
		/* merge: .(goto)(877, 852, 877) */
		reached[0][852] = 1;
		;
		/* merge: .(goto)(877, 854, 877) */
		reached[0][854] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(877, 856, 877) */
		reached[0][856] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(877, 857, 877) */
		reached[0][857] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(877, 858, 877) */
		reached[0][858] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 306: // STATE 856 - protocol.pml:311 - [bsent[((me*2)+j)] = 1] (0:877:3 - 10)
		IfNotBlocked
		reached[0][856] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(877, 857, 877) */
		reached[0][857] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(877, 858, 877) */
		reached[0][858] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 307: // STATE 859 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][859] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 308: // STATE 860 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+j)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][860] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 309: // STATE 861 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (863:0:0 - 1)
		IfNotBlocked
		reached[0][861] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 862, 863) */
		reached[0][862] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 310: // STATE 863 - protocol.pml:122 - [link[((me*6)+i)]!4,j,cost] (877:0:2 - 1)
		IfNotBlocked
		reached[0][863] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->j)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, ((int)((P0 *)_this)->j), ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(877, 864, 877) */
		reached[0][864] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(877, 868, 877) */
		reached[0][868] = 1;
		;
		/* merge: .(goto)(877, 873, 877) */
		reached[0][873] = 1;
		;
		/* merge: i = (i+1)(877, 874, 877) */
		reached[0][874] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 311: // STATE 866 - protocol.pml:124 - [(1)] (877:0:1 - 1)
		IfNotBlocked
		reached[0][866] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(877, 868, 877) */
		reached[0][868] = 1;
		;
		/* merge: .(goto)(877, 873, 877) */
		reached[0][873] = 1;
		;
		/* merge: i = (i+1)(877, 874, 877) */
		reached[0][874] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 312: // STATE 871 - protocol.pml:316 - [(1)] (877:0:1 - 1)
		IfNotBlocked
		reached[0][871] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(877, 873, 877) */
		reached[0][873] = 1;
		;
		/* merge: i = (i+1)(877, 874, 877) */
		reached[0][874] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 313: // STATE 874 - protocol.pml:316 - [i = (i+1)] (0:877:1 - 5)
		IfNotBlocked
		reached[0][874] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 878, 877) */
		reached[0][878] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 314: // STATE 880 - protocol.pml:273 - [ex[((me*2)+j)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][880] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 315: // STATE 881 - protocol.pml:275 - [((dec[((me*2)+j)]||((bfrom[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][881] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 316: // STATE 882 - protocol.pml:275 - [(1)] (910:0:1 - 1)
		IfNotBlocked
		reached[0][882] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(910, 894, 910) */
		reached[0][894] = 1;
		;
		/* merge: .(goto)(910, 900, 910) */
		reached[0][900] = 1;
		;
		/* merge: .(goto)(910, 904, 910) */
		reached[0][904] = 1;
		;
		/* merge: .(goto)(910, 906, 910) */
		reached[0][906] = 1;
		;
		/* merge: j = (j+1)(910, 907, 910) */
		reached[0][907] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 317: // STATE 884 - protocol.pml:277 - [bfrom[((me*2)+j)] = (bfrom[((me*2)+j)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][884] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 318: // STATE 885 - protocol.pml:280 - [(((!(anyb[((me*2)+j)])||(cost<bcost[((me*2)+j)]))||((cost==bcost[((me*2)+j)])&&(me<bbid[((me*2)+j)]))))] (910:0:4 - 1)
		IfNotBlocked
		reached[0][885] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+j)] = 1(910, 886, 910) */
		reached[0][886] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = cost(910, 887, 910) */
		reached[0][887] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = me(910, 888, 910) */
		reached[0][888] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(910, 892, 910) */
		reached[0][892] = 1;
		;
		/* merge: .(goto)(910, 894, 910) */
		reached[0][894] = 1;
		;
		/* merge: .(goto)(910, 900, 910) */
		reached[0][900] = 1;
		;
		/* merge: .(goto)(910, 904, 910) */
		reached[0][904] = 1;
		;
		/* merge: .(goto)(910, 906, 910) */
		reached[0][906] = 1;
		;
		/* merge: j = (j+1)(910, 907, 910) */
		reached[0][907] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 10 */
	case 319: // STATE 890 - protocol.pml:284 - [(1)] (910:0:1 - 1)
		IfNotBlocked
		reached[0][890] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(910, 892, 910) */
		reached[0][892] = 1;
		;
		/* merge: .(goto)(910, 894, 910) */
		reached[0][894] = 1;
		;
		/* merge: .(goto)(910, 900, 910) */
		reached[0][900] = 1;
		;
		/* merge: .(goto)(910, 904, 910) */
		reached[0][904] = 1;
		;
		/* merge: .(goto)(910, 906, 910) */
		reached[0][906] = 1;
		;
		/* merge: j = (j+1)(910, 907, 910) */
		reached[0][907] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 320: // STATE 898 - protocol.pml:184 - [(1)] (910:0:1 - 1)
		IfNotBlocked
		reached[0][898] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(910, 900, 910) */
		reached[0][900] = 1;
		;
		/* merge: .(goto)(910, 904, 910) */
		reached[0][904] = 1;
		;
		/* merge: .(goto)(910, 906, 910) */
		reached[0][906] = 1;
		;
		/* merge: j = (j+1)(910, 907, 910) */
		reached[0][907] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 321: // STATE 902 - protocol.pml:186 - [(1)] (910:0:1 - 1)
		IfNotBlocked
		reached[0][902] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(910, 904, 910) */
		reached[0][904] = 1;
		;
		/* merge: .(goto)(910, 906, 910) */
		reached[0][906] = 1;
		;
		/* merge: j = (j+1)(910, 907, 910) */
		reached[0][907] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 322: // STATE 907 - protocol.pml:189 - [j = (j+1)] (0:910:1 - 11)
		IfNotBlocked
		reached[0][907] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 911, 910) */
		reached[0][911] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 323: // STATE 914 - protocol.pml:192 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][914] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 916, 2997) */
		reached[0][916] = 1;
		;
		/* merge: .(goto)(2997, 918, 2997) */
		reached[0][918] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 324: // STATE 1097 - protocol.pml:435 - [.(goto)] (0:2997:0 - 5)
		IfNotBlocked
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 325: // STATE 920 - protocol.pml:430 - [((k==REQ))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][920] = 1;
		if (!((((P0 *)_this)->k==5)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 326: // STATE 921 - protocol.pml:325 - [((broken[me]||(((x>>((me/2)-1))&1)==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][921] = 1;
		if (!((((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])||(((((int)((P0 *)_this)->x)>>((((int)((P0 *)_this)->me)/2)-1))&1)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 327: // STATE 924 - protocol.pml:328 - [((((ex[((me*2)+2)]&&dec[((me*2)+2)])&&hw[((me*2)+2)])&&(y==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][924] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]))&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]))&&(((int)((P0 *)_this)->y)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 328: // STATE 926 - protocol.pml:329 - [((ex[((me*2)+2)]&&dec[((me*2)+2)]))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][926] = 1;
		if (!((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 329: // STATE 927 - protocol.pml:266 - [ex[((me*2)+2)] = 0] (0:1026:13 - 1)
		IfNotBlocked
		reached[0][927] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+2)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+2)] = 0(1026, 928, 1026) */
		reached[0][928] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+2)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+2)] = 0(1026, 929, 1026) */
		reached[0][929] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+2)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+2)] = 0(1026, 930, 1026) */
		reached[0][930] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+2)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+2)] = 0(1026, 931, 1026) */
		reached[0][931] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+2)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+2)] = 0(1026, 932, 1026) */
		reached[0][932] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+2)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+2)] = 0(1026, 933, 1026) */
		reached[0][933] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+2)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+2)] = 0(1026, 934, 1026) */
		reached[0][934] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+2)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+2)] = 0(1026, 935, 1026) */
		reached[0][935] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+2)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+2)] = 0(1026, 936, 1026) */
		reached[0][936] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+2)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+2)] = 0(1026, 937, 1026) */
		reached[0][937] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+2)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+2)] = 0(1026, 938, 1026) */
		reached[0][938] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+2)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: .(goto)(1026, 943, 1026) */
		reached[0][943] = 1;
		;
		/* merge: ex[((me*2)+2)] = 1(1026, 944, 1026) */
		reached[0][944] = 1;
		(trpt+1)->bup.ovals[12] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+2)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 13 */
	case 330: // STATE 941 - protocol.pml:330 - [(1)] (1026:0:1 - 1)
		IfNotBlocked
		reached[0][941] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1026, 943, 1026) */
		reached[0][943] = 1;
		;
		/* merge: ex[((me*2)+2)] = 1(1026, 944, 1026) */
		reached[0][944] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+2)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 331: // STATE 944 - protocol.pml:332 - [ex[((me*2)+2)] = 1] (0:1026:1 - 3)
		IfNotBlocked
		reached[0][944] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+2)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 332: // STATE 945 - protocol.pml:334 - [(bsent[((me*2)+2)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][945] = 1;
		if (!(((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 333: // STATE 948 - protocol.pml:336 - [hreq[((me*2)+2)] = 1] (0:960:2 - 1)
		IfNotBlocked
		reached[0][948] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+2)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: i = 2(960, 949, 960) */
		reached[0][949] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 961, 960) */
		reached[0][961] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 334: // STATE 950 - protocol.pml:339 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][950] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 335: // STATE 951 - protocol.pml:340 - [((((i>=2)&&(((i/2)-1)==((me/2)-1)))&&!(kf[((me*6)+i)])))] (960:0:2 - 1)
		IfNotBlocked
		reached[0][951] = 1;
		if (!((((((int)((P0 *)_this)->i)>=2)&&(((((int)((P0 *)_this)->i)/2)-1)==((((int)((P0 *)_this)->me)/2)-1)))&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		/* merge: cand[((me*2)+2)] = (cand[((me*2)+2)]|(1<<i))(960, 952, 960) */
		reached[0][952] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+2), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ])|(1<<((int)((P0 *)_this)->i)));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+2)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: .(goto)(960, 956, 960) */
		reached[0][956] = 1;
		;
		/* merge: i = (i+1)(960, 957, 960) */
		reached[0][957] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 961, 960) */
		reached[0][961] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 336: // STATE 954 - protocol.pml:341 - [(1)] (960:0:1 - 1)
		IfNotBlocked
		reached[0][954] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(960, 956, 960) */
		reached[0][956] = 1;
		;
		/* merge: i = (i+1)(960, 957, 960) */
		reached[0][957] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 961, 960) */
		reached[0][961] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 337: // STATE 957 - protocol.pml:342 - [i = (i+1)] (0:960:1 - 3)
		IfNotBlocked
		reached[0][957] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 961, 960) */
		reached[0][961] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 338: // STATE 963 - protocol.pml:293 - [(broken[me])] (1006:0:4 - 1)
		IfNotBlocked
		reached[0][963] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(1006, 964, 1006) */
		reached[0][964] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1006, 983, 1006) */
		reached[0][983] = 1;
		;
		/* merge: bsent[((me*2)+2)] = 1(1006, 985, 1006) */
		reached[0][985] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+2)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+2)] = (cost==0)(1006, 986, 1006) */
		reached[0][986] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+2)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: i = 2(1006, 987, 1006) */
		reached[0][987] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 339: // STATE 966 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (1006:0:4 - 1)
		IfNotBlocked
		reached[0][966] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+2)])) -> (0) : (3) )(1006, 967, 1006) */
		reached[0][967] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1006, 981, 1006) */
		reached[0][981] = 1;
		;
		/* merge: .(goto)(1006, 983, 1006) */
		reached[0][983] = 1;
		;
		/* merge: bsent[((me*2)+2)] = 1(1006, 985, 1006) */
		reached[0][985] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+2)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+2)] = (cost==0)(1006, 986, 1006) */
		reached[0][986] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+2)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: i = 2(1006, 987, 1006) */
		reached[0][987] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 340: // STATE 969 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (1006:0:4 - 1)
		IfNotBlocked
		reached[0][969] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(1006, 970, 1006) */
		reached[0][970] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1006, 979, 1006) */
		reached[0][979] = 1;
		;
		/* merge: .(goto)(1006, 981, 1006) */
		reached[0][981] = 1;
		;
		/* merge: .(goto)(1006, 983, 1006) */
		reached[0][983] = 1;
		;
		/* merge: bsent[((me*2)+2)] = 1(1006, 985, 1006) */
		reached[0][985] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+2)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+2)] = (cost==0)(1006, 986, 1006) */
		reached[0][986] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+2)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: i = 2(1006, 987, 1006) */
		reached[0][987] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 341: // STATE 971 - protocol.pml:301 - [((hloc[me]!=0))] (1006:0:4 - 1)
		IfNotBlocked
		reached[0][971] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(1006, 972, 1006) */
		reached[0][972] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1006, 979, 1006) */
		reached[0][979] = 1;
		;
		/* merge: .(goto)(1006, 981, 1006) */
		reached[0][981] = 1;
		;
		/* merge: .(goto)(1006, 983, 1006) */
		reached[0][983] = 1;
		;
		/* merge: bsent[((me*2)+2)] = 1(1006, 985, 1006) */
		reached[0][985] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+2)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+2)] = (cost==0)(1006, 986, 1006) */
		reached[0][986] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+2)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: i = 2(1006, 987, 1006) */
		reached[0][987] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 342: // STATE 974 - protocol.pml:302 - [cost = 1] (0:1006:4 - 1)
		IfNotBlocked
		reached[0][974] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1006, 977, 1006) */
		reached[0][977] = 1;
		;
		/* merge: .(goto)(1006, 979, 1006) */
		reached[0][979] = 1;
		;
		/* merge: .(goto)(1006, 981, 1006) */
		reached[0][981] = 1;
		;
		/* merge: .(goto)(1006, 983, 1006) */
		reached[0][983] = 1;
		;
		/* merge: bsent[((me*2)+2)] = 1(1006, 985, 1006) */
		reached[0][985] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+2)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+2)] = (cost==0)(1006, 986, 1006) */
		reached[0][986] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+2)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: i = 2(1006, 987, 1006) */
		reached[0][987] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 343: // STATE 975 - protocol.pml:302 - [cost = 2] (0:1006:4 - 1)
		IfNotBlocked
		reached[0][975] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1006, 977, 1006) */
		reached[0][977] = 1;
		;
		/* merge: .(goto)(1006, 979, 1006) */
		reached[0][979] = 1;
		;
		/* merge: .(goto)(1006, 981, 1006) */
		reached[0][981] = 1;
		;
		/* merge: .(goto)(1006, 983, 1006) */
		reached[0][983] = 1;
		;
		/* merge: bsent[((me*2)+2)] = 1(1006, 985, 1006) */
		reached[0][985] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+2)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+2)] = (cost==0)(1006, 986, 1006) */
		reached[0][986] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+2)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: i = 2(1006, 987, 1006) */
		reached[0][987] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 344: // STATE 985 - protocol.pml:311 - [bsent[((me*2)+2)] = 1] (0:1006:3 - 10)
		IfNotBlocked
		reached[0][985] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+2)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+2)] = (cost==0)(1006, 986, 1006) */
		reached[0][986] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+2)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: i = 2(1006, 987, 1006) */
		reached[0][987] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 345: // STATE 988 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][988] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 346: // STATE 989 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+2)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][989] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 347: // STATE 990 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (992:0:0 - 1)
		IfNotBlocked
		reached[0][990] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 991, 992) */
		reached[0][991] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 348: // STATE 992 - protocol.pml:122 - [link[((me*6)+i)]!4,2,cost] (1006:0:2 - 1)
		IfNotBlocked
		reached[0][992] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 2); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, 2, ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(1006, 993, 1006) */
		reached[0][993] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(1006, 997, 1006) */
		reached[0][997] = 1;
		;
		/* merge: .(goto)(1006, 1002, 1006) */
		reached[0][1002] = 1;
		;
		/* merge: i = (i+1)(1006, 1003, 1006) */
		reached[0][1003] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 349: // STATE 995 - protocol.pml:124 - [(1)] (1006:0:1 - 1)
		IfNotBlocked
		reached[0][995] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1006, 997, 1006) */
		reached[0][997] = 1;
		;
		/* merge: .(goto)(1006, 1002, 1006) */
		reached[0][1002] = 1;
		;
		/* merge: i = (i+1)(1006, 1003, 1006) */
		reached[0][1003] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 350: // STATE 1000 - protocol.pml:316 - [(1)] (1006:0:1 - 1)
		IfNotBlocked
		reached[0][1000] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1006, 1002, 1006) */
		reached[0][1002] = 1;
		;
		/* merge: i = (i+1)(1006, 1003, 1006) */
		reached[0][1003] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 351: // STATE 1003 - protocol.pml:316 - [i = (i+1)] (0:1006:1 - 5)
		IfNotBlocked
		reached[0][1003] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1007, 1006) */
		reached[0][1007] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 352: // STATE 1009 - protocol.pml:273 - [ex[((me*2)+2)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1009] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+2)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 353: // STATE 1010 - protocol.pml:275 - [((dec[((me*2)+2)]||((bfrom[((me*2)+2)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1010] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 354: // STATE 1013 - protocol.pml:277 - [bfrom[((me*2)+2)] = (bfrom[((me*2)+2)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1013] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+2), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+2)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 355: // STATE 1014 - protocol.pml:280 - [(((!(anyb[((me*2)+2)])||(cost<bcost[((me*2)+2)]))||((cost==bcost[((me*2)+2)])&&(me<bbid[((me*2)+2)]))))] (1030:0:3 - 1)
		IfNotBlocked
		reached[0][1014] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+2)] = 1(1030, 1015, 1030) */
		reached[0][1015] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+2), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+2)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+2)] = cost(1030, 1016, 1030) */
		reached[0][1016] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+2), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+2)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+2)] = me(1030, 1017, 1030) */
		reached[0][1017] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+2), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+2)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+2), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 1021, 1030) */
		reached[0][1021] = 1;
		;
		/* merge: .(goto)(0, 1023, 1030) */
		reached[0][1023] = 1;
		;
		/* merge: .(goto)(0, 1027, 1030) */
		reached[0][1027] = 1;
		;
		/* merge: .(goto)(0, 1029, 1030) */
		reached[0][1029] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 356: // STATE 1030 - protocol.pml:348 - [(1)] (2997:0:0 - 11)
		IfNotBlocked
		reached[0][1030] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 357: // STATE 1032 - protocol.pml:431 - [((k==BID))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1032] = 1;
		if (!((((P0 *)_this)->k==4)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 358: // STATE 1033 - protocol.pml:273 - [ex[((me*2)+x)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1033] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:x)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 359: // STATE 1034 - protocol.pml:275 - [((dec[((me*2)+x)]||((bfrom[((me*2)+x)]>>2)&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1034] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])>>2)&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 360: // STATE 1035 - protocol.pml:275 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1035] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1047, 2997) */
		reached[0][1047] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 361: // STATE 1047 - protocol.pml:287 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][1047] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 362: // STATE 1037 - protocol.pml:277 - [bfrom[((me*2)+x)] = (bfrom[((me*2)+x)]|(1<<2))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1037] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])|(1<<2));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:x)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 363: // STATE 1038 - protocol.pml:280 - [(((!(anyb[((me*2)+x)])||(y<bcost[((me*2)+x)]))||((y==bcost[((me*2)+x)])&&(2<bbid[((me*2)+x)]))))] (2997:0:3 - 1)
		IfNotBlocked
		reached[0][1038] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))||(((int)((P0 *)_this)->y)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))||((((int)((P0 *)_this)->y)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))&&(2<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+x)] = 1(2997, 1039, 2997) */
		reached[0][1039] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:x)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+x)] = y(2997, 1040, 2997) */
		reached[0][1040] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = ((int)((P0 *)_this)->y);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:x)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+x)] = 2(2997, 1041, 2997) */
		reached[0][1041] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 2;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:x)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 1045, 2997) */
		reached[0][1045] = 1;
		;
		/* merge: .(goto)(2997, 1047, 2997) */
		reached[0][1047] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 364: // STATE 1043 - protocol.pml:284 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1043] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1045, 2997) */
		reached[0][1045] = 1;
		;
		/* merge: .(goto)(2997, 1047, 2997) */
		reached[0][1047] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 365: // STATE 1049 - protocol.pml:432 - [((k==REPLY))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1049] = 1;
		if (!((((P0 *)_this)->k==3)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 366: // STATE 1050 - protocol.pml:231 - [(kf[((me*6)+2)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1050] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+2), 36) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 367: // STATE 1051 - protocol.pml:231 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1051] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1079, 2997) */
		reached[0][1079] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 368: // STATE 1079 - protocol.pml:245 - [.(goto)] (0:2997:0 - 10)
		IfNotBlocked
		reached[0][1079] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 369: // STATE 1052 - protocol.pml:232 - [((!(ractive[me])||(((rreplied[me]>>y)&1)&&(rhelper[((me*2)+y)]!=2))))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1052] = 1;
		if (!(( !(((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))||(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ])!=2)))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 370: // STATE 1053 - protocol.pml:236 - [((ractive[me]&&rinside[me]))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1053] = 1;
		if (!((((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ])&&((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ]))))
			continue;
		/* merge: rextra[me] = (rextra[me]|(1<<2))(2997, 1054, 2997) */
		reached[0][1054] = 1;
		(trpt+1)->bup.oval = ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<2));
#ifdef VAR_RANGES
		logval("rextra[Agent:me]", ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 1066, 2997) */
		reached[0][1066] = 1;
		;
		/* merge: .(goto)(2997, 1079, 2997) */
		reached[0][1079] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 371: // STATE 1056 - protocol.pml:120 - [(!(kc[((me*6)+2)]))] (1058:0:0 - 1)
		IfNotBlocked
		reached[0][1056] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+2), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+2)]))(0, 1057, 1058) */
		reached[0][1057] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+2), 36) ])), "(!q_full(link[((me*6)+2)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 372: // STATE 1058 - protocol.pml:122 - [link[((me*6)+2)]!2,me,0] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1058] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+2), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+2), 36) ]);
		sprintf(simtmp, "%d", 2); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->me)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+2), 36) ], 0, 2, ((int)((P0 *)_this)->me), 0, 3);
		/* merge: inq[2] = (inq[2]+1)(2997, 1059, 2997) */
		reached[0][1059] = 1;
		(trpt+1)->bup.oval = ((int)now.inq[2]);
		now.inq[2] = (((int)now.inq[2])+1);
#ifdef VAR_RANGES
		logval("inq[2]", ((int)now.inq[2]));
#endif
		;
		/* merge: .(goto)(2997, 1063, 2997) */
		reached[0][1063] = 1;
		;
		/* merge: .(goto)(2997, 1066, 2997) */
		reached[0][1066] = 1;
		;
		/* merge: .(goto)(2997, 1079, 2997) */
		reached[0][1079] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 373: // STATE 1061 - protocol.pml:124 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1061] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1063, 2997) */
		reached[0][1063] = 1;
		;
		/* merge: .(goto)(2997, 1066, 2997) */
		reached[0][1066] = 1;
		;
		/* merge: .(goto)(2997, 1079, 2997) */
		reached[0][1079] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 374: // STATE 1067 - protocol.pml:239 - [(((rreplied[me]>>y)&1))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1067] = 1;
		if (!(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 375: // STATE 1068 - protocol.pml:239 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1068] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1079, 2997) */
		reached[0][1079] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 376: // STATE 1070 - protocol.pml:241 - [rreplied[me] = (rreplied[me]|(1<<y))] (0:1076:2 - 1)
		IfNotBlocked
		reached[0][1070] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<((int)((P0 *)_this)->y)));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: rhelper[((me*2)+y)] = 2(1076, 1071, 1076) */
		reached[0][1071] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]);
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = 2;
#ifdef VAR_RANGES
		logval("rhelper[((Agent:me*2)+Agent:y)]", ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 377: // STATE 1072 - protocol.pml:243 - [((rreplied[me]==3))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1072] = 1;
		if (!((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])==3)))
			continue;
		/* merge: answered[me] = 1(2997, 1073, 2997) */
		reached[0][1073] = 1;
		(trpt+1)->bup.oval = ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.answered[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("answered[Agent:me]", ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 1077, 2997) */
		reached[0][1077] = 1;
		;
		/* merge: .(goto)(2997, 1079, 2997) */
		reached[0][1079] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 378: // STATE 1075 - protocol.pml:243 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1075] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1077, 2997) */
		reached[0][1077] = 1;
		;
		/* merge: .(goto)(2997, 1079, 2997) */
		reached[0][1079] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 379: // STATE 1081 - protocol.pml:433 - [((k==CONFIRM))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1081] = 1;
		if (!((((P0 *)_this)->k==2)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 380: // STATE 1082 - protocol.pml:418 - [(served[((me*2)+x)])] (1089:0:2 - 1)
		IfNotBlocked
		reached[0][1082] = 1;
		if (!(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))
			continue;
		/* merge: served[((me*2)+x)] = 0(1089, 1083, 1089) */
		reached[0][1083] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(1089, 1084, 1089) */
		reached[0][1084] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 381: // STATE 1085 - protocol.pml:421 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1085] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(2997, 1086, 2997) */
		reached[0][1086] = 1;
		(trpt+1)->bup.oval = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2997, 1090, 2997) */
		reached[0][1090] = 1;
		;
		/* merge: .(goto)(2997, 1094, 2997) */
		reached[0][1094] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 382: // STATE 1088 - protocol.pml:421 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1088] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1090, 2997) */
		reached[0][1090] = 1;
		;
		/* merge: .(goto)(2997, 1094, 2997) */
		reached[0][1094] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 383: // STATE 1094 - protocol.pml:424 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][1094] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 384: // STATE 1092 - protocol.pml:422 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1092] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1094, 2997) */
		reached[0][1094] = 1;
		;
		/* merge: .(goto)(2997, 1097, 2997) */
		reached[0][1097] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 385: // STATE 1100 - protocol.pml:479 - [link[((3*6)+me)]?k,x,y] (1464:0:4 - 1)
		reached[0][1100] = 1;
		if (q_len(now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ]) == 0) continue;

		XX=1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((P0 *)_this)->k;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->x);
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->y);
		;
		((P0 *)_this)->k = qrecv(now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, 0);
#ifdef VAR_RANGES
		logval("Agent:k", ((P0 *)_this)->k);
#endif
		;
		((P0 *)_this)->x = qrecv(now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, 0);
#ifdef VAR_RANGES
		logval("Agent:x", ((int)((P0 *)_this)->x));
#endif
		;
		((P0 *)_this)->y = qrecv(now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, 1);
#ifdef VAR_RANGES
		logval("Agent:y", ((int)((P0 *)_this)->y));
#endif
		;
		
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[32];
			sprintf(simvals, "%d?", now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ]);
		sprintf(simtmp, "%d", ((P0 *)_this)->k); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->x)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->y)); strcat(simvals, simtmp);		}
#endif
		;
		/* merge: inq[me] = (inq[me]-1)(0, 1101, 1464) */
		reached[0][1101] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.inq[ Index(((P0 *)_this)->me, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ])-1);
#ifdef VAR_RANGES
		logval("inq[Agent:me]", ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 4; goto P999; /* 1 */
	case 386: // STATE 1102 - protocol.pml:429 - [((k==WARN))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1102] = 1;
		if (!((((P0 *)_this)->k==1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 387: // STATE 1103 - protocol.pml:131 - [(kf[((me*6)+x)])] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1103] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ])))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 388: // STATE 1104 - protocol.pml:131 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1104] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1284, 2997) */
		reached[0][1284] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 389: // STATE 1284 - protocol.pml:195 - [.(goto)] (0:2997:0 - 11)
		IfNotBlocked
		reached[0][1284] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 390: // STATE 1106 - protocol.pml:133 - [kf[((me*6)+x)] = 1] (0:1281:2 - 1)
		IfNotBlocked
		reached[0][1106] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = 1;
#ifdef VAR_RANGES
		logval("kf[((Agent:me*6)+Agent:x)]", ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		/* merge: kc[((me*6)+x)] = (y==M_CRASH)(1281, 1107, 1281) */
		reached[0][1107] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = (((int)((P0 *)_this)->y)==6);
#ifdef VAR_RANGES
		logval("kc[((Agent:me*6)+Agent:x)]", ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 391: // STATE 1108 - protocol.pml:136 - [((((me<2)&&ractive[me])&&!(rinside[me])))] (1120:0:1 - 1)
		IfNotBlocked
		reached[0][1108] = 1;
		if (!((((((int)((P0 *)_this)->me)<2)&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&& !(((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ])))))
			continue;
		/* merge: j = 0(0, 1109, 1120) */
		reached[0][1109] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1121, 1120) */
		reached[0][1121] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 392: // STATE 1110 - protocol.pml:140 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1110] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 393: // STATE 1111 - protocol.pml:142 - [((((rreplied[me]>>j)&1)&&(rhelper[((me*2)+j)]==x)))] (1120:0:2 - 1)
		IfNotBlocked
		reached[0][1111] = 1;
		if (!((((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->j))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 4) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: rreplied[me] = (rreplied[me]&~((1<<j)))(1120, 1112, 1120) */
		reached[0][1112] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])& ~((1<<((int)((P0 *)_this)->j))));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(1120, 1116, 1120) */
		reached[0][1116] = 1;
		;
		/* merge: j = (j+1)(1120, 1117, 1120) */
		reached[0][1117] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1121, 1120) */
		reached[0][1121] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 394: // STATE 1114 - protocol.pml:144 - [(1)] (1120:0:1 - 1)
		IfNotBlocked
		reached[0][1114] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1120, 1116, 1120) */
		reached[0][1116] = 1;
		;
		/* merge: j = (j+1)(1120, 1117, 1120) */
		reached[0][1117] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1121, 1120) */
		reached[0][1121] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 395: // STATE 1117 - protocol.pml:146 - [j = (j+1)] (0:1120:1 - 3)
		IfNotBlocked
		reached[0][1117] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1121, 1120) */
		reached[0][1121] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 396: // STATE 1123 - protocol.pml:150 - [(((x>=2)&&(((3&~(rreplied[me]))>>((x/2)-1))&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1123] = 1;
		if (!(((((int)((P0 *)_this)->x)>=2)&&(((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))>>((((int)((P0 *)_this)->x)/2)-1))&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 397: // STATE 1124 - protocol.pml:211 - [chi = ( (1) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1124] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (1) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 398: // STATE 1125 - protocol.pml:213 - [(1)] (1150:0:2 - 1)
		IfNotBlocked
		reached[0][1125] = 1;
		if (!(1))
			continue;
		/* merge: rresends[me] = 1(1150, 1126, 1150) */
		reached[0][1126] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(1150, 1130, 1150) */
		reached[0][1130] = 1;
		;
		/* merge: i = 2(1150, 1131, 1150) */
		reached[0][1131] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1151, 1150) */
		reached[0][1151] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 399: // STATE 1128 - protocol.pml:214 - [requested[me] = 1] (0:1150:2 - 1)
		IfNotBlocked
		reached[0][1128] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(1150, 1130, 1150) */
		reached[0][1130] = 1;
		;
		/* merge: i = 2(1150, 1131, 1150) */
		reached[0][1131] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1151, 1150) */
		reached[0][1151] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 400: // STATE 1131 - protocol.pml:216 - [i = 2] (0:1150:1 - 3)
		IfNotBlocked
		reached[0][1131] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1151, 1150) */
		reached[0][1151] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 401: // STATE 1132 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1132] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 402: // STATE 1133 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1133] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 403: // STATE 1134 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (1136:0:0 - 1)
		IfNotBlocked
		reached[0][1134] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 1135, 1136) */
		reached[0][1135] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 404: // STATE 1136 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (1150:0:2 - 1)
		IfNotBlocked
		reached[0][1136] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(1150, 1137, 1150) */
		reached[0][1137] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(1150, 1141, 1150) */
		reached[0][1141] = 1;
		;
		/* merge: .(goto)(1150, 1146, 1150) */
		reached[0][1146] = 1;
		;
		/* merge: i = (i+1)(1150, 1147, 1150) */
		reached[0][1147] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1151, 1150) */
		reached[0][1151] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 405: // STATE 1139 - protocol.pml:124 - [(1)] (1150:0:1 - 1)
		IfNotBlocked
		reached[0][1139] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1150, 1141, 1150) */
		reached[0][1141] = 1;
		;
		/* merge: .(goto)(1150, 1146, 1150) */
		reached[0][1146] = 1;
		;
		/* merge: i = (i+1)(1150, 1147, 1150) */
		reached[0][1147] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1151, 1150) */
		reached[0][1151] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 406: // STATE 1144 - protocol.pml:221 - [(1)] (1150:0:1 - 1)
		IfNotBlocked
		reached[0][1144] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1150, 1146, 1150) */
		reached[0][1146] = 1;
		;
		/* merge: i = (i+1)(1150, 1147, 1150) */
		reached[0][1147] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1151, 1150) */
		reached[0][1151] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 407: // STATE 1147 - protocol.pml:223 - [i = (i+1)] (0:1150:1 - 5)
		IfNotBlocked
		reached[0][1147] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1151, 1150) */
		reached[0][1151] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 408: // STATE 1155 - protocol.pml:151 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1155] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1157, 2997) */
		reached[0][1157] = 1;
		;
		/* merge: .(goto)(2997, 1282, 2997) */
		reached[0][1282] = 1;
		;
		/* merge: .(goto)(2997, 1284, 2997) */
		reached[0][1284] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 409: // STATE 1158 - protocol.pml:153 - [((me>=2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1158] = 1;
		if (!((((int)((P0 *)_this)->me)>=2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 410: // STATE 1159 - protocol.pml:156 - [(((x<2)&&served[((me*2)+x)]))] (1166:0:2 - 1)
		IfNotBlocked
		reached[0][1159] = 1;
		if (!(((((int)((P0 *)_this)->x)<2)&&((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))
			continue;
		/* merge: served[((me*2)+x)] = 0(1166, 1160, 1166) */
		reached[0][1160] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(1166, 1161, 1166) */
		reached[0][1161] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 411: // STATE 1162 - protocol.pml:160 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (1276:0:2 - 1)
		IfNotBlocked
		reached[0][1162] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(1276, 1163, 1276) */
		reached[0][1163] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(1276, 1167, 1276) */
		reached[0][1167] = 1;
		;
		/* merge: .(goto)(1276, 1171, 1276) */
		reached[0][1171] = 1;
		;
		/* merge: j = 0(1276, 1172, 1276) */
		reached[0][1172] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 412: // STATE 1165 - protocol.pml:161 - [(1)] (1276:0:1 - 1)
		IfNotBlocked
		reached[0][1165] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1276, 1167, 1276) */
		reached[0][1167] = 1;
		;
		/* merge: .(goto)(1276, 1171, 1276) */
		reached[0][1171] = 1;
		;
		/* merge: j = 0(1276, 1172, 1276) */
		reached[0][1172] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 413: // STATE 1169 - protocol.pml:163 - [(1)] (1276:0:1 - 1)
		IfNotBlocked
		reached[0][1169] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1276, 1171, 1276) */
		reached[0][1171] = 1;
		;
		/* merge: j = 0(1276, 1172, 1276) */
		reached[0][1172] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 414: // STATE 1172 - protocol.pml:167 - [j = 0] (0:1276:1 - 5)
		IfNotBlocked
		reached[0][1172] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 415: // STATE 1173 - protocol.pml:169 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1173] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 416: // STATE 1174 - protocol.pml:171 - [((j==x))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1174] = 1;
		if (!((((int)((P0 *)_this)->j)==((int)((P0 *)_this)->x))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 417: // STATE 1175 - protocol.pml:266 - [ex[((me*2)+j)] = 0] (0:1276:13 - 1)
		IfNotBlocked
		reached[0][1175] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+j)] = 0(1276, 1176, 1276) */
		reached[0][1176] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+Agent:j)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+j)] = 0(1276, 1177, 1276) */
		reached[0][1177] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+Agent:j)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+j)] = 0(1276, 1178, 1276) */
		reached[0][1178] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+j)] = 0(1276, 1179, 1276) */
		reached[0][1179] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+Agent:j)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+j)] = 0(1276, 1180, 1276) */
		reached[0][1180] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+j)] = 0(1276, 1181, 1276) */
		reached[0][1181] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = 0(1276, 1182, 1276) */
		reached[0][1182] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = 0(1276, 1183, 1276) */
		reached[0][1183] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(1276, 1184, 1276) */
		reached[0][1184] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+j)] = 0(1276, 1185, 1276) */
		reached[0][1185] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = 0(1276, 1186, 1276) */
		reached[0][1186] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(1276, 1272, 1276) */
		reached[0][1272] = 1;
		;
		/* merge: j = (j+1)(1276, 1273, 1276) */
		reached[0][1273] = 1;
		(trpt+1)->bup.ovals[12] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 14 */
	case 418: // STATE 1189 - protocol.pml:173 - [cand[((me*2)+j)] = (cand[((me*2)+j)]&~((1<<x)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1189] = 1;
		(trpt+1)->bup.oval = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])& ~((1<<((int)((P0 *)_this)->x))));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 419: // STATE 1190 - protocol.pml:175 - [(((dec[((me*2)+j)]&&hw[((me*2)+j)])&&(winner[((me*2)+j)]==x)))] (1269:0:1 - 1)
		IfNotBlocked
		reached[0][1190] = 1;
		if (!(((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: hw[((me*2)+j)] = 0(0, 1191, 1269) */
		reached[0][1191] = 1;
		(trpt+1)->bup.oval = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 1195, 1269) */
		reached[0][1195] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 420: // STATE 1196 - protocol.pml:179 - [((((ex[((me*2)+j)]&&!(dec[((me*2)+j)]))&&anyb[((me*2)+j)])&&(bbid[((me*2)+j)]==x)))] (1265:0:2 - 1)
		IfNotBlocked
		reached[0][1196] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))&&((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: bfrom[((me*2)+j)] = 0(1265, 1197, 1265) */
		reached[0][1197] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(1265, 1198, 1265) */
		reached[0][1198] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 421: // STATE 1199 - protocol.pml:183 - [((bsent[((me*2)+j)]&&((cand[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1199] = 1;
		if (!((((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 422: // STATE 1200 - protocol.pml:293 - [(broken[me])] (1243:0:4 - 1)
		IfNotBlocked
		reached[0][1200] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(1243, 1201, 1243) */
		reached[0][1201] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1243, 1220, 1243) */
		reached[0][1220] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1243, 1222, 1243) */
		reached[0][1222] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1243, 1223, 1243) */
		reached[0][1223] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1243, 1224, 1243) */
		reached[0][1224] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 423: // STATE 1203 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (1243:0:4 - 1)
		IfNotBlocked
		reached[0][1203] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+j)])) -> (0) : (3) )(1243, 1204, 1243) */
		reached[0][1204] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1243, 1218, 1243) */
		reached[0][1218] = 1;
		;
		/* merge: .(goto)(1243, 1220, 1243) */
		reached[0][1220] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1243, 1222, 1243) */
		reached[0][1222] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1243, 1223, 1243) */
		reached[0][1223] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1243, 1224, 1243) */
		reached[0][1224] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 424: // STATE 1206 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (1243:0:4 - 1)
		IfNotBlocked
		reached[0][1206] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(1243, 1207, 1243) */
		reached[0][1207] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1243, 1216, 1243) */
		reached[0][1216] = 1;
		;
		/* merge: .(goto)(1243, 1218, 1243) */
		reached[0][1218] = 1;
		;
		/* merge: .(goto)(1243, 1220, 1243) */
		reached[0][1220] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1243, 1222, 1243) */
		reached[0][1222] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1243, 1223, 1243) */
		reached[0][1223] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1243, 1224, 1243) */
		reached[0][1224] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 425: // STATE 1208 - protocol.pml:301 - [((hloc[me]!=0))] (1243:0:4 - 1)
		IfNotBlocked
		reached[0][1208] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(1243, 1209, 1243) */
		reached[0][1209] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1243, 1216, 1243) */
		reached[0][1216] = 1;
		;
		/* merge: .(goto)(1243, 1218, 1243) */
		reached[0][1218] = 1;
		;
		/* merge: .(goto)(1243, 1220, 1243) */
		reached[0][1220] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1243, 1222, 1243) */
		reached[0][1222] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1243, 1223, 1243) */
		reached[0][1223] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1243, 1224, 1243) */
		reached[0][1224] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 426: // STATE 1211 - protocol.pml:302 - [cost = 1] (0:1243:4 - 1)
		IfNotBlocked
		reached[0][1211] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1243, 1214, 1243) */
		reached[0][1214] = 1;
		;
		/* merge: .(goto)(1243, 1216, 1243) */
		reached[0][1216] = 1;
		;
		/* merge: .(goto)(1243, 1218, 1243) */
		reached[0][1218] = 1;
		;
		/* merge: .(goto)(1243, 1220, 1243) */
		reached[0][1220] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1243, 1222, 1243) */
		reached[0][1222] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1243, 1223, 1243) */
		reached[0][1223] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1243, 1224, 1243) */
		reached[0][1224] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 427: // STATE 1212 - protocol.pml:302 - [cost = 2] (0:1243:4 - 1)
		IfNotBlocked
		reached[0][1212] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1243, 1214, 1243) */
		reached[0][1214] = 1;
		;
		/* merge: .(goto)(1243, 1216, 1243) */
		reached[0][1216] = 1;
		;
		/* merge: .(goto)(1243, 1218, 1243) */
		reached[0][1218] = 1;
		;
		/* merge: .(goto)(1243, 1220, 1243) */
		reached[0][1220] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1243, 1222, 1243) */
		reached[0][1222] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1243, 1223, 1243) */
		reached[0][1223] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1243, 1224, 1243) */
		reached[0][1224] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 428: // STATE 1222 - protocol.pml:311 - [bsent[((me*2)+j)] = 1] (0:1243:3 - 10)
		IfNotBlocked
		reached[0][1222] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1243, 1223, 1243) */
		reached[0][1223] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1243, 1224, 1243) */
		reached[0][1224] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 429: // STATE 1225 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1225] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 430: // STATE 1226 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+j)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1226] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 431: // STATE 1227 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (1229:0:0 - 1)
		IfNotBlocked
		reached[0][1227] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 1228, 1229) */
		reached[0][1228] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 432: // STATE 1229 - protocol.pml:122 - [link[((me*6)+i)]!4,j,cost] (1243:0:2 - 1)
		IfNotBlocked
		reached[0][1229] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->j)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, ((int)((P0 *)_this)->j), ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(1243, 1230, 1243) */
		reached[0][1230] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(1243, 1234, 1243) */
		reached[0][1234] = 1;
		;
		/* merge: .(goto)(1243, 1239, 1243) */
		reached[0][1239] = 1;
		;
		/* merge: i = (i+1)(1243, 1240, 1243) */
		reached[0][1240] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 433: // STATE 1232 - protocol.pml:124 - [(1)] (1243:0:1 - 1)
		IfNotBlocked
		reached[0][1232] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1243, 1234, 1243) */
		reached[0][1234] = 1;
		;
		/* merge: .(goto)(1243, 1239, 1243) */
		reached[0][1239] = 1;
		;
		/* merge: i = (i+1)(1243, 1240, 1243) */
		reached[0][1240] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 434: // STATE 1237 - protocol.pml:316 - [(1)] (1243:0:1 - 1)
		IfNotBlocked
		reached[0][1237] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1243, 1239, 1243) */
		reached[0][1239] = 1;
		;
		/* merge: i = (i+1)(1243, 1240, 1243) */
		reached[0][1240] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 435: // STATE 1240 - protocol.pml:316 - [i = (i+1)] (0:1243:1 - 5)
		IfNotBlocked
		reached[0][1240] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1244, 1243) */
		reached[0][1244] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 436: // STATE 1246 - protocol.pml:273 - [ex[((me*2)+j)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1246] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 437: // STATE 1247 - protocol.pml:275 - [((dec[((me*2)+j)]||((bfrom[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1247] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 438: // STATE 1248 - protocol.pml:275 - [(1)] (1276:0:1 - 1)
		IfNotBlocked
		reached[0][1248] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1276, 1260, 1276) */
		reached[0][1260] = 1;
		;
		/* merge: .(goto)(1276, 1266, 1276) */
		reached[0][1266] = 1;
		;
		/* merge: .(goto)(1276, 1270, 1276) */
		reached[0][1270] = 1;
		;
		/* merge: .(goto)(1276, 1272, 1276) */
		reached[0][1272] = 1;
		;
		/* merge: j = (j+1)(1276, 1273, 1276) */
		reached[0][1273] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 439: // STATE 1250 - protocol.pml:277 - [bfrom[((me*2)+j)] = (bfrom[((me*2)+j)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1250] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 440: // STATE 1251 - protocol.pml:280 - [(((!(anyb[((me*2)+j)])||(cost<bcost[((me*2)+j)]))||((cost==bcost[((me*2)+j)])&&(me<bbid[((me*2)+j)]))))] (1276:0:4 - 1)
		IfNotBlocked
		reached[0][1251] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+j)] = 1(1276, 1252, 1276) */
		reached[0][1252] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = cost(1276, 1253, 1276) */
		reached[0][1253] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = me(1276, 1254, 1276) */
		reached[0][1254] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(1276, 1258, 1276) */
		reached[0][1258] = 1;
		;
		/* merge: .(goto)(1276, 1260, 1276) */
		reached[0][1260] = 1;
		;
		/* merge: .(goto)(1276, 1266, 1276) */
		reached[0][1266] = 1;
		;
		/* merge: .(goto)(1276, 1270, 1276) */
		reached[0][1270] = 1;
		;
		/* merge: .(goto)(1276, 1272, 1276) */
		reached[0][1272] = 1;
		;
		/* merge: j = (j+1)(1276, 1273, 1276) */
		reached[0][1273] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 10 */
	case 441: // STATE 1256 - protocol.pml:284 - [(1)] (1276:0:1 - 1)
		IfNotBlocked
		reached[0][1256] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1276, 1258, 1276) */
		reached[0][1258] = 1;
		;
		/* merge: .(goto)(1276, 1260, 1276) */
		reached[0][1260] = 1;
		;
		/* merge: .(goto)(1276, 1266, 1276) */
		reached[0][1266] = 1;
		;
		/* merge: .(goto)(1276, 1270, 1276) */
		reached[0][1270] = 1;
		;
		/* merge: .(goto)(1276, 1272, 1276) */
		reached[0][1272] = 1;
		;
		/* merge: j = (j+1)(1276, 1273, 1276) */
		reached[0][1273] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 442: // STATE 1264 - protocol.pml:184 - [(1)] (1276:0:1 - 1)
		IfNotBlocked
		reached[0][1264] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1276, 1266, 1276) */
		reached[0][1266] = 1;
		;
		/* merge: .(goto)(1276, 1270, 1276) */
		reached[0][1270] = 1;
		;
		/* merge: .(goto)(1276, 1272, 1276) */
		reached[0][1272] = 1;
		;
		/* merge: j = (j+1)(1276, 1273, 1276) */
		reached[0][1273] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 443: // STATE 1268 - protocol.pml:186 - [(1)] (1276:0:1 - 1)
		IfNotBlocked
		reached[0][1268] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1276, 1270, 1276) */
		reached[0][1270] = 1;
		;
		/* merge: .(goto)(1276, 1272, 1276) */
		reached[0][1272] = 1;
		;
		/* merge: j = (j+1)(1276, 1273, 1276) */
		reached[0][1273] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 444: // STATE 1273 - protocol.pml:189 - [j = (j+1)] (0:1276:1 - 11)
		IfNotBlocked
		reached[0][1273] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1277, 1276) */
		reached[0][1277] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 445: // STATE 1280 - protocol.pml:192 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1280] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1282, 2997) */
		reached[0][1282] = 1;
		;
		/* merge: .(goto)(2997, 1284, 2997) */
		reached[0][1284] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 446: // STATE 1463 - protocol.pml:435 - [.(goto)] (0:2997:0 - 5)
		IfNotBlocked
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 447: // STATE 1286 - protocol.pml:430 - [((k==REQ))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1286] = 1;
		if (!((((P0 *)_this)->k==5)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 448: // STATE 1287 - protocol.pml:325 - [((broken[me]||(((x>>((me/2)-1))&1)==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1287] = 1;
		if (!((((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])||(((((int)((P0 *)_this)->x)>>((((int)((P0 *)_this)->me)/2)-1))&1)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 449: // STATE 1290 - protocol.pml:328 - [((((ex[((me*2)+3)]&&dec[((me*2)+3)])&&hw[((me*2)+3)])&&(y==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1290] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]))&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]))&&(((int)((P0 *)_this)->y)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 450: // STATE 1292 - protocol.pml:329 - [((ex[((me*2)+3)]&&dec[((me*2)+3)]))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1292] = 1;
		if (!((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 451: // STATE 1293 - protocol.pml:266 - [ex[((me*2)+3)] = 0] (0:1392:13 - 1)
		IfNotBlocked
		reached[0][1293] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+3)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+3)] = 0(1392, 1294, 1392) */
		reached[0][1294] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+3)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+3)] = 0(1392, 1295, 1392) */
		reached[0][1295] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+3)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+3)] = 0(1392, 1296, 1392) */
		reached[0][1296] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+3)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+3)] = 0(1392, 1297, 1392) */
		reached[0][1297] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+3)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+3)] = 0(1392, 1298, 1392) */
		reached[0][1298] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+3)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+3)] = 0(1392, 1299, 1392) */
		reached[0][1299] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+3)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+3)] = 0(1392, 1300, 1392) */
		reached[0][1300] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+3)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+3)] = 0(1392, 1301, 1392) */
		reached[0][1301] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+3)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+3)] = 0(1392, 1302, 1392) */
		reached[0][1302] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+3)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+3)] = 0(1392, 1303, 1392) */
		reached[0][1303] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+3)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+3)] = 0(1392, 1304, 1392) */
		reached[0][1304] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+3)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: .(goto)(1392, 1309, 1392) */
		reached[0][1309] = 1;
		;
		/* merge: ex[((me*2)+3)] = 1(1392, 1310, 1392) */
		reached[0][1310] = 1;
		(trpt+1)->bup.ovals[12] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+3)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 13 */
	case 452: // STATE 1307 - protocol.pml:330 - [(1)] (1392:0:1 - 1)
		IfNotBlocked
		reached[0][1307] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1392, 1309, 1392) */
		reached[0][1309] = 1;
		;
		/* merge: ex[((me*2)+3)] = 1(1392, 1310, 1392) */
		reached[0][1310] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+3)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 453: // STATE 1310 - protocol.pml:332 - [ex[((me*2)+3)] = 1] (0:1392:1 - 3)
		IfNotBlocked
		reached[0][1310] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+3)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 454: // STATE 1311 - protocol.pml:334 - [(bsent[((me*2)+3)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1311] = 1;
		if (!(((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 455: // STATE 1314 - protocol.pml:336 - [hreq[((me*2)+3)] = 1] (0:1326:2 - 1)
		IfNotBlocked
		reached[0][1314] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+3)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: i = 2(1326, 1315, 1326) */
		reached[0][1315] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1327, 1326) */
		reached[0][1327] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 456: // STATE 1316 - protocol.pml:339 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1316] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 457: // STATE 1317 - protocol.pml:340 - [((((i>=2)&&(((i/2)-1)==((me/2)-1)))&&!(kf[((me*6)+i)])))] (1326:0:2 - 1)
		IfNotBlocked
		reached[0][1317] = 1;
		if (!((((((int)((P0 *)_this)->i)>=2)&&(((((int)((P0 *)_this)->i)/2)-1)==((((int)((P0 *)_this)->me)/2)-1)))&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		/* merge: cand[((me*2)+3)] = (cand[((me*2)+3)]|(1<<i))(1326, 1318, 1326) */
		reached[0][1318] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+3), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ])|(1<<((int)((P0 *)_this)->i)));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+3)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: .(goto)(1326, 1322, 1326) */
		reached[0][1322] = 1;
		;
		/* merge: i = (i+1)(1326, 1323, 1326) */
		reached[0][1323] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1327, 1326) */
		reached[0][1327] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 458: // STATE 1320 - protocol.pml:341 - [(1)] (1326:0:1 - 1)
		IfNotBlocked
		reached[0][1320] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1326, 1322, 1326) */
		reached[0][1322] = 1;
		;
		/* merge: i = (i+1)(1326, 1323, 1326) */
		reached[0][1323] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1327, 1326) */
		reached[0][1327] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 459: // STATE 1323 - protocol.pml:342 - [i = (i+1)] (0:1326:1 - 3)
		IfNotBlocked
		reached[0][1323] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1327, 1326) */
		reached[0][1327] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 460: // STATE 1329 - protocol.pml:293 - [(broken[me])] (1372:0:4 - 1)
		IfNotBlocked
		reached[0][1329] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(1372, 1330, 1372) */
		reached[0][1330] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1372, 1349, 1372) */
		reached[0][1349] = 1;
		;
		/* merge: bsent[((me*2)+3)] = 1(1372, 1351, 1372) */
		reached[0][1351] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+3)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+3)] = (cost==0)(1372, 1352, 1372) */
		reached[0][1352] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+3)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: i = 2(1372, 1353, 1372) */
		reached[0][1353] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 461: // STATE 1332 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (1372:0:4 - 1)
		IfNotBlocked
		reached[0][1332] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+3)])) -> (0) : (3) )(1372, 1333, 1372) */
		reached[0][1333] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1372, 1347, 1372) */
		reached[0][1347] = 1;
		;
		/* merge: .(goto)(1372, 1349, 1372) */
		reached[0][1349] = 1;
		;
		/* merge: bsent[((me*2)+3)] = 1(1372, 1351, 1372) */
		reached[0][1351] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+3)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+3)] = (cost==0)(1372, 1352, 1372) */
		reached[0][1352] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+3)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: i = 2(1372, 1353, 1372) */
		reached[0][1353] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 462: // STATE 1335 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (1372:0:4 - 1)
		IfNotBlocked
		reached[0][1335] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(1372, 1336, 1372) */
		reached[0][1336] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1372, 1345, 1372) */
		reached[0][1345] = 1;
		;
		/* merge: .(goto)(1372, 1347, 1372) */
		reached[0][1347] = 1;
		;
		/* merge: .(goto)(1372, 1349, 1372) */
		reached[0][1349] = 1;
		;
		/* merge: bsent[((me*2)+3)] = 1(1372, 1351, 1372) */
		reached[0][1351] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+3)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+3)] = (cost==0)(1372, 1352, 1372) */
		reached[0][1352] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+3)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: i = 2(1372, 1353, 1372) */
		reached[0][1353] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 463: // STATE 1337 - protocol.pml:301 - [((hloc[me]!=0))] (1372:0:4 - 1)
		IfNotBlocked
		reached[0][1337] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(1372, 1338, 1372) */
		reached[0][1338] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1372, 1345, 1372) */
		reached[0][1345] = 1;
		;
		/* merge: .(goto)(1372, 1347, 1372) */
		reached[0][1347] = 1;
		;
		/* merge: .(goto)(1372, 1349, 1372) */
		reached[0][1349] = 1;
		;
		/* merge: bsent[((me*2)+3)] = 1(1372, 1351, 1372) */
		reached[0][1351] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+3)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+3)] = (cost==0)(1372, 1352, 1372) */
		reached[0][1352] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+3)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: i = 2(1372, 1353, 1372) */
		reached[0][1353] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 464: // STATE 1340 - protocol.pml:302 - [cost = 1] (0:1372:4 - 1)
		IfNotBlocked
		reached[0][1340] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1372, 1343, 1372) */
		reached[0][1343] = 1;
		;
		/* merge: .(goto)(1372, 1345, 1372) */
		reached[0][1345] = 1;
		;
		/* merge: .(goto)(1372, 1347, 1372) */
		reached[0][1347] = 1;
		;
		/* merge: .(goto)(1372, 1349, 1372) */
		reached[0][1349] = 1;
		;
		/* merge: bsent[((me*2)+3)] = 1(1372, 1351, 1372) */
		reached[0][1351] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+3)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+3)] = (cost==0)(1372, 1352, 1372) */
		reached[0][1352] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+3)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: i = 2(1372, 1353, 1372) */
		reached[0][1353] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 465: // STATE 1341 - protocol.pml:302 - [cost = 2] (0:1372:4 - 1)
		IfNotBlocked
		reached[0][1341] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1372, 1343, 1372) */
		reached[0][1343] = 1;
		;
		/* merge: .(goto)(1372, 1345, 1372) */
		reached[0][1345] = 1;
		;
		/* merge: .(goto)(1372, 1347, 1372) */
		reached[0][1347] = 1;
		;
		/* merge: .(goto)(1372, 1349, 1372) */
		reached[0][1349] = 1;
		;
		/* merge: bsent[((me*2)+3)] = 1(1372, 1351, 1372) */
		reached[0][1351] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+3)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+3)] = (cost==0)(1372, 1352, 1372) */
		reached[0][1352] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+3)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: i = 2(1372, 1353, 1372) */
		reached[0][1353] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 466: // STATE 1351 - protocol.pml:311 - [bsent[((me*2)+3)] = 1] (0:1372:3 - 10)
		IfNotBlocked
		reached[0][1351] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+3)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+3)] = (cost==0)(1372, 1352, 1372) */
		reached[0][1352] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+3)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: i = 2(1372, 1353, 1372) */
		reached[0][1353] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 467: // STATE 1354 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1354] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 468: // STATE 1355 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+3)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1355] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 469: // STATE 1356 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (1358:0:0 - 1)
		IfNotBlocked
		reached[0][1356] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 1357, 1358) */
		reached[0][1357] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 470: // STATE 1358 - protocol.pml:122 - [link[((me*6)+i)]!4,3,cost] (1372:0:2 - 1)
		IfNotBlocked
		reached[0][1358] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, 3, ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(1372, 1359, 1372) */
		reached[0][1359] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(1372, 1363, 1372) */
		reached[0][1363] = 1;
		;
		/* merge: .(goto)(1372, 1368, 1372) */
		reached[0][1368] = 1;
		;
		/* merge: i = (i+1)(1372, 1369, 1372) */
		reached[0][1369] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 471: // STATE 1361 - protocol.pml:124 - [(1)] (1372:0:1 - 1)
		IfNotBlocked
		reached[0][1361] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1372, 1363, 1372) */
		reached[0][1363] = 1;
		;
		/* merge: .(goto)(1372, 1368, 1372) */
		reached[0][1368] = 1;
		;
		/* merge: i = (i+1)(1372, 1369, 1372) */
		reached[0][1369] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 472: // STATE 1366 - protocol.pml:316 - [(1)] (1372:0:1 - 1)
		IfNotBlocked
		reached[0][1366] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1372, 1368, 1372) */
		reached[0][1368] = 1;
		;
		/* merge: i = (i+1)(1372, 1369, 1372) */
		reached[0][1369] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 473: // STATE 1369 - protocol.pml:316 - [i = (i+1)] (0:1372:1 - 5)
		IfNotBlocked
		reached[0][1369] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1373, 1372) */
		reached[0][1373] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 474: // STATE 1375 - protocol.pml:273 - [ex[((me*2)+3)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1375] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+3)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 475: // STATE 1376 - protocol.pml:275 - [((dec[((me*2)+3)]||((bfrom[((me*2)+3)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1376] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 476: // STATE 1379 - protocol.pml:277 - [bfrom[((me*2)+3)] = (bfrom[((me*2)+3)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1379] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+3), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+3)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 477: // STATE 1380 - protocol.pml:280 - [(((!(anyb[((me*2)+3)])||(cost<bcost[((me*2)+3)]))||((cost==bcost[((me*2)+3)])&&(me<bbid[((me*2)+3)]))))] (1396:0:3 - 1)
		IfNotBlocked
		reached[0][1380] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+3)] = 1(1396, 1381, 1396) */
		reached[0][1381] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+3), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+3)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+3)] = cost(1396, 1382, 1396) */
		reached[0][1382] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+3), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+3)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+3)] = me(1396, 1383, 1396) */
		reached[0][1383] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+3), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+3)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+3), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 1387, 1396) */
		reached[0][1387] = 1;
		;
		/* merge: .(goto)(0, 1389, 1396) */
		reached[0][1389] = 1;
		;
		/* merge: .(goto)(0, 1393, 1396) */
		reached[0][1393] = 1;
		;
		/* merge: .(goto)(0, 1395, 1396) */
		reached[0][1395] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 478: // STATE 1396 - protocol.pml:348 - [(1)] (2997:0:0 - 11)
		IfNotBlocked
		reached[0][1396] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 479: // STATE 1398 - protocol.pml:431 - [((k==BID))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1398] = 1;
		if (!((((P0 *)_this)->k==4)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 480: // STATE 1399 - protocol.pml:273 - [ex[((me*2)+x)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1399] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:x)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 481: // STATE 1400 - protocol.pml:275 - [((dec[((me*2)+x)]||((bfrom[((me*2)+x)]>>3)&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1400] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])>>3)&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 482: // STATE 1401 - protocol.pml:275 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1401] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1413, 2997) */
		reached[0][1413] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 483: // STATE 1413 - protocol.pml:287 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][1413] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 484: // STATE 1403 - protocol.pml:277 - [bfrom[((me*2)+x)] = (bfrom[((me*2)+x)]|(1<<3))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1403] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])|(1<<3));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:x)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 485: // STATE 1404 - protocol.pml:280 - [(((!(anyb[((me*2)+x)])||(y<bcost[((me*2)+x)]))||((y==bcost[((me*2)+x)])&&(3<bbid[((me*2)+x)]))))] (2997:0:3 - 1)
		IfNotBlocked
		reached[0][1404] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))||(((int)((P0 *)_this)->y)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))||((((int)((P0 *)_this)->y)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))&&(3<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+x)] = 1(2997, 1405, 2997) */
		reached[0][1405] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:x)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+x)] = y(2997, 1406, 2997) */
		reached[0][1406] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = ((int)((P0 *)_this)->y);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:x)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+x)] = 3(2997, 1407, 2997) */
		reached[0][1407] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 3;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:x)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 1411, 2997) */
		reached[0][1411] = 1;
		;
		/* merge: .(goto)(2997, 1413, 2997) */
		reached[0][1413] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 486: // STATE 1409 - protocol.pml:284 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1409] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1411, 2997) */
		reached[0][1411] = 1;
		;
		/* merge: .(goto)(2997, 1413, 2997) */
		reached[0][1413] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 487: // STATE 1415 - protocol.pml:432 - [((k==REPLY))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1415] = 1;
		if (!((((P0 *)_this)->k==3)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 488: // STATE 1416 - protocol.pml:231 - [(kf[((me*6)+3)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1416] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+3), 36) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 489: // STATE 1417 - protocol.pml:231 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1417] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1445, 2997) */
		reached[0][1445] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 490: // STATE 1445 - protocol.pml:245 - [.(goto)] (0:2997:0 - 10)
		IfNotBlocked
		reached[0][1445] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 491: // STATE 1418 - protocol.pml:232 - [((!(ractive[me])||(((rreplied[me]>>y)&1)&&(rhelper[((me*2)+y)]!=3))))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1418] = 1;
		if (!(( !(((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))||(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ])!=3)))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 492: // STATE 1419 - protocol.pml:236 - [((ractive[me]&&rinside[me]))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1419] = 1;
		if (!((((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ])&&((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ]))))
			continue;
		/* merge: rextra[me] = (rextra[me]|(1<<3))(2997, 1420, 2997) */
		reached[0][1420] = 1;
		(trpt+1)->bup.oval = ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<3));
#ifdef VAR_RANGES
		logval("rextra[Agent:me]", ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 1432, 2997) */
		reached[0][1432] = 1;
		;
		/* merge: .(goto)(2997, 1445, 2997) */
		reached[0][1445] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 493: // STATE 1422 - protocol.pml:120 - [(!(kc[((me*6)+3)]))] (1424:0:0 - 1)
		IfNotBlocked
		reached[0][1422] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+3), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+3)]))(0, 1423, 1424) */
		reached[0][1423] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+3), 36) ])), "(!q_full(link[((me*6)+3)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 494: // STATE 1424 - protocol.pml:122 - [link[((me*6)+3)]!2,me,0] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1424] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+3), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+3), 36) ]);
		sprintf(simtmp, "%d", 2); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->me)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+3), 36) ], 0, 2, ((int)((P0 *)_this)->me), 0, 3);
		/* merge: inq[3] = (inq[3]+1)(2997, 1425, 2997) */
		reached[0][1425] = 1;
		(trpt+1)->bup.oval = ((int)now.inq[3]);
		now.inq[3] = (((int)now.inq[3])+1);
#ifdef VAR_RANGES
		logval("inq[3]", ((int)now.inq[3]));
#endif
		;
		/* merge: .(goto)(2997, 1429, 2997) */
		reached[0][1429] = 1;
		;
		/* merge: .(goto)(2997, 1432, 2997) */
		reached[0][1432] = 1;
		;
		/* merge: .(goto)(2997, 1445, 2997) */
		reached[0][1445] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 495: // STATE 1427 - protocol.pml:124 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1427] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1429, 2997) */
		reached[0][1429] = 1;
		;
		/* merge: .(goto)(2997, 1432, 2997) */
		reached[0][1432] = 1;
		;
		/* merge: .(goto)(2997, 1445, 2997) */
		reached[0][1445] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 496: // STATE 1433 - protocol.pml:239 - [(((rreplied[me]>>y)&1))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1433] = 1;
		if (!(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 497: // STATE 1434 - protocol.pml:239 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1434] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1445, 2997) */
		reached[0][1445] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 498: // STATE 1436 - protocol.pml:241 - [rreplied[me] = (rreplied[me]|(1<<y))] (0:1442:2 - 1)
		IfNotBlocked
		reached[0][1436] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<((int)((P0 *)_this)->y)));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: rhelper[((me*2)+y)] = 3(1442, 1437, 1442) */
		reached[0][1437] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]);
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = 3;
#ifdef VAR_RANGES
		logval("rhelper[((Agent:me*2)+Agent:y)]", ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 499: // STATE 1438 - protocol.pml:243 - [((rreplied[me]==3))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1438] = 1;
		if (!((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])==3)))
			continue;
		/* merge: answered[me] = 1(2997, 1439, 2997) */
		reached[0][1439] = 1;
		(trpt+1)->bup.oval = ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.answered[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("answered[Agent:me]", ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 1443, 2997) */
		reached[0][1443] = 1;
		;
		/* merge: .(goto)(2997, 1445, 2997) */
		reached[0][1445] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 500: // STATE 1441 - protocol.pml:243 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1441] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1443, 2997) */
		reached[0][1443] = 1;
		;
		/* merge: .(goto)(2997, 1445, 2997) */
		reached[0][1445] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 501: // STATE 1447 - protocol.pml:433 - [((k==CONFIRM))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1447] = 1;
		if (!((((P0 *)_this)->k==2)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 502: // STATE 1448 - protocol.pml:418 - [(served[((me*2)+x)])] (1455:0:2 - 1)
		IfNotBlocked
		reached[0][1448] = 1;
		if (!(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))
			continue;
		/* merge: served[((me*2)+x)] = 0(1455, 1449, 1455) */
		reached[0][1449] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(1455, 1450, 1455) */
		reached[0][1450] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 503: // STATE 1451 - protocol.pml:421 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1451] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(2997, 1452, 2997) */
		reached[0][1452] = 1;
		(trpt+1)->bup.oval = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2997, 1456, 2997) */
		reached[0][1456] = 1;
		;
		/* merge: .(goto)(2997, 1460, 2997) */
		reached[0][1460] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 504: // STATE 1454 - protocol.pml:421 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1454] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1456, 2997) */
		reached[0][1456] = 1;
		;
		/* merge: .(goto)(2997, 1460, 2997) */
		reached[0][1460] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 505: // STATE 1460 - protocol.pml:424 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][1460] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 506: // STATE 1458 - protocol.pml:422 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1458] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1460, 2997) */
		reached[0][1460] = 1;
		;
		/* merge: .(goto)(2997, 1463, 2997) */
		reached[0][1463] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 507: // STATE 1466 - protocol.pml:480 - [link[((4*6)+me)]?k,x,y] (1830:0:4 - 1)
		reached[0][1466] = 1;
		if (q_len(now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ]) == 0) continue;

		XX=1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((P0 *)_this)->k;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->x);
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->y);
		;
		((P0 *)_this)->k = qrecv(now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, 0);
#ifdef VAR_RANGES
		logval("Agent:k", ((P0 *)_this)->k);
#endif
		;
		((P0 *)_this)->x = qrecv(now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, 0);
#ifdef VAR_RANGES
		logval("Agent:x", ((int)((P0 *)_this)->x));
#endif
		;
		((P0 *)_this)->y = qrecv(now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, 1);
#ifdef VAR_RANGES
		logval("Agent:y", ((int)((P0 *)_this)->y));
#endif
		;
		
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[32];
			sprintf(simvals, "%d?", now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ]);
		sprintf(simtmp, "%d", ((P0 *)_this)->k); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->x)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->y)); strcat(simvals, simtmp);		}
#endif
		;
		/* merge: inq[me] = (inq[me]-1)(0, 1467, 1830) */
		reached[0][1467] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.inq[ Index(((P0 *)_this)->me, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ])-1);
#ifdef VAR_RANGES
		logval("inq[Agent:me]", ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 4; goto P999; /* 1 */
	case 508: // STATE 1468 - protocol.pml:429 - [((k==WARN))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1468] = 1;
		if (!((((P0 *)_this)->k==1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 509: // STATE 1469 - protocol.pml:131 - [(kf[((me*6)+x)])] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1469] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ])))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 510: // STATE 1470 - protocol.pml:131 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1470] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1650, 2997) */
		reached[0][1650] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 511: // STATE 1650 - protocol.pml:195 - [.(goto)] (0:2997:0 - 11)
		IfNotBlocked
		reached[0][1650] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 512: // STATE 1472 - protocol.pml:133 - [kf[((me*6)+x)] = 1] (0:1647:2 - 1)
		IfNotBlocked
		reached[0][1472] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = 1;
#ifdef VAR_RANGES
		logval("kf[((Agent:me*6)+Agent:x)]", ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		/* merge: kc[((me*6)+x)] = (y==M_CRASH)(1647, 1473, 1647) */
		reached[0][1473] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = (((int)((P0 *)_this)->y)==6);
#ifdef VAR_RANGES
		logval("kc[((Agent:me*6)+Agent:x)]", ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 513: // STATE 1474 - protocol.pml:136 - [((((me<2)&&ractive[me])&&!(rinside[me])))] (1486:0:1 - 1)
		IfNotBlocked
		reached[0][1474] = 1;
		if (!((((((int)((P0 *)_this)->me)<2)&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&& !(((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ])))))
			continue;
		/* merge: j = 0(0, 1475, 1486) */
		reached[0][1475] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1487, 1486) */
		reached[0][1487] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 514: // STATE 1476 - protocol.pml:140 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1476] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 515: // STATE 1477 - protocol.pml:142 - [((((rreplied[me]>>j)&1)&&(rhelper[((me*2)+j)]==x)))] (1486:0:2 - 1)
		IfNotBlocked
		reached[0][1477] = 1;
		if (!((((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->j))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 4) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: rreplied[me] = (rreplied[me]&~((1<<j)))(1486, 1478, 1486) */
		reached[0][1478] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])& ~((1<<((int)((P0 *)_this)->j))));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(1486, 1482, 1486) */
		reached[0][1482] = 1;
		;
		/* merge: j = (j+1)(1486, 1483, 1486) */
		reached[0][1483] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1487, 1486) */
		reached[0][1487] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 516: // STATE 1480 - protocol.pml:144 - [(1)] (1486:0:1 - 1)
		IfNotBlocked
		reached[0][1480] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1486, 1482, 1486) */
		reached[0][1482] = 1;
		;
		/* merge: j = (j+1)(1486, 1483, 1486) */
		reached[0][1483] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1487, 1486) */
		reached[0][1487] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 517: // STATE 1483 - protocol.pml:146 - [j = (j+1)] (0:1486:1 - 3)
		IfNotBlocked
		reached[0][1483] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1487, 1486) */
		reached[0][1487] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 518: // STATE 1489 - protocol.pml:150 - [(((x>=2)&&(((3&~(rreplied[me]))>>((x/2)-1))&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1489] = 1;
		if (!(((((int)((P0 *)_this)->x)>=2)&&(((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))>>((((int)((P0 *)_this)->x)/2)-1))&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 519: // STATE 1490 - protocol.pml:211 - [chi = ( (1) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1490] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (1) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 520: // STATE 1491 - protocol.pml:213 - [(1)] (1516:0:2 - 1)
		IfNotBlocked
		reached[0][1491] = 1;
		if (!(1))
			continue;
		/* merge: rresends[me] = 1(1516, 1492, 1516) */
		reached[0][1492] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(1516, 1496, 1516) */
		reached[0][1496] = 1;
		;
		/* merge: i = 2(1516, 1497, 1516) */
		reached[0][1497] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1517, 1516) */
		reached[0][1517] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 521: // STATE 1494 - protocol.pml:214 - [requested[me] = 1] (0:1516:2 - 1)
		IfNotBlocked
		reached[0][1494] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(1516, 1496, 1516) */
		reached[0][1496] = 1;
		;
		/* merge: i = 2(1516, 1497, 1516) */
		reached[0][1497] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1517, 1516) */
		reached[0][1517] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 522: // STATE 1497 - protocol.pml:216 - [i = 2] (0:1516:1 - 3)
		IfNotBlocked
		reached[0][1497] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1517, 1516) */
		reached[0][1517] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 523: // STATE 1498 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1498] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 524: // STATE 1499 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1499] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 525: // STATE 1500 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (1502:0:0 - 1)
		IfNotBlocked
		reached[0][1500] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 1501, 1502) */
		reached[0][1501] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 526: // STATE 1502 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (1516:0:2 - 1)
		IfNotBlocked
		reached[0][1502] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(1516, 1503, 1516) */
		reached[0][1503] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(1516, 1507, 1516) */
		reached[0][1507] = 1;
		;
		/* merge: .(goto)(1516, 1512, 1516) */
		reached[0][1512] = 1;
		;
		/* merge: i = (i+1)(1516, 1513, 1516) */
		reached[0][1513] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1517, 1516) */
		reached[0][1517] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 527: // STATE 1505 - protocol.pml:124 - [(1)] (1516:0:1 - 1)
		IfNotBlocked
		reached[0][1505] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1516, 1507, 1516) */
		reached[0][1507] = 1;
		;
		/* merge: .(goto)(1516, 1512, 1516) */
		reached[0][1512] = 1;
		;
		/* merge: i = (i+1)(1516, 1513, 1516) */
		reached[0][1513] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1517, 1516) */
		reached[0][1517] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 528: // STATE 1510 - protocol.pml:221 - [(1)] (1516:0:1 - 1)
		IfNotBlocked
		reached[0][1510] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1516, 1512, 1516) */
		reached[0][1512] = 1;
		;
		/* merge: i = (i+1)(1516, 1513, 1516) */
		reached[0][1513] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1517, 1516) */
		reached[0][1517] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 529: // STATE 1513 - protocol.pml:223 - [i = (i+1)] (0:1516:1 - 5)
		IfNotBlocked
		reached[0][1513] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1517, 1516) */
		reached[0][1517] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 530: // STATE 1521 - protocol.pml:151 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1521] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1523, 2997) */
		reached[0][1523] = 1;
		;
		/* merge: .(goto)(2997, 1648, 2997) */
		reached[0][1648] = 1;
		;
		/* merge: .(goto)(2997, 1650, 2997) */
		reached[0][1650] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 531: // STATE 1524 - protocol.pml:153 - [((me>=2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1524] = 1;
		if (!((((int)((P0 *)_this)->me)>=2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 532: // STATE 1525 - protocol.pml:156 - [(((x<2)&&served[((me*2)+x)]))] (1532:0:2 - 1)
		IfNotBlocked
		reached[0][1525] = 1;
		if (!(((((int)((P0 *)_this)->x)<2)&&((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))
			continue;
		/* merge: served[((me*2)+x)] = 0(1532, 1526, 1532) */
		reached[0][1526] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(1532, 1527, 1532) */
		reached[0][1527] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 533: // STATE 1528 - protocol.pml:160 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (1642:0:2 - 1)
		IfNotBlocked
		reached[0][1528] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(1642, 1529, 1642) */
		reached[0][1529] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(1642, 1533, 1642) */
		reached[0][1533] = 1;
		;
		/* merge: .(goto)(1642, 1537, 1642) */
		reached[0][1537] = 1;
		;
		/* merge: j = 0(1642, 1538, 1642) */
		reached[0][1538] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 534: // STATE 1531 - protocol.pml:161 - [(1)] (1642:0:1 - 1)
		IfNotBlocked
		reached[0][1531] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1642, 1533, 1642) */
		reached[0][1533] = 1;
		;
		/* merge: .(goto)(1642, 1537, 1642) */
		reached[0][1537] = 1;
		;
		/* merge: j = 0(1642, 1538, 1642) */
		reached[0][1538] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 535: // STATE 1535 - protocol.pml:163 - [(1)] (1642:0:1 - 1)
		IfNotBlocked
		reached[0][1535] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1642, 1537, 1642) */
		reached[0][1537] = 1;
		;
		/* merge: j = 0(1642, 1538, 1642) */
		reached[0][1538] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 536: // STATE 1538 - protocol.pml:167 - [j = 0] (0:1642:1 - 5)
		IfNotBlocked
		reached[0][1538] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 537: // STATE 1539 - protocol.pml:169 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1539] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 538: // STATE 1540 - protocol.pml:171 - [((j==x))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1540] = 1;
		if (!((((int)((P0 *)_this)->j)==((int)((P0 *)_this)->x))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 539: // STATE 1541 - protocol.pml:266 - [ex[((me*2)+j)] = 0] (0:1642:13 - 1)
		IfNotBlocked
		reached[0][1541] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+j)] = 0(1642, 1542, 1642) */
		reached[0][1542] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+Agent:j)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+j)] = 0(1642, 1543, 1642) */
		reached[0][1543] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+Agent:j)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+j)] = 0(1642, 1544, 1642) */
		reached[0][1544] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+j)] = 0(1642, 1545, 1642) */
		reached[0][1545] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+Agent:j)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+j)] = 0(1642, 1546, 1642) */
		reached[0][1546] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+j)] = 0(1642, 1547, 1642) */
		reached[0][1547] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = 0(1642, 1548, 1642) */
		reached[0][1548] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = 0(1642, 1549, 1642) */
		reached[0][1549] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(1642, 1550, 1642) */
		reached[0][1550] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+j)] = 0(1642, 1551, 1642) */
		reached[0][1551] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = 0(1642, 1552, 1642) */
		reached[0][1552] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(1642, 1638, 1642) */
		reached[0][1638] = 1;
		;
		/* merge: j = (j+1)(1642, 1639, 1642) */
		reached[0][1639] = 1;
		(trpt+1)->bup.ovals[12] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 14 */
	case 540: // STATE 1555 - protocol.pml:173 - [cand[((me*2)+j)] = (cand[((me*2)+j)]&~((1<<x)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1555] = 1;
		(trpt+1)->bup.oval = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])& ~((1<<((int)((P0 *)_this)->x))));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 541: // STATE 1556 - protocol.pml:175 - [(((dec[((me*2)+j)]&&hw[((me*2)+j)])&&(winner[((me*2)+j)]==x)))] (1635:0:1 - 1)
		IfNotBlocked
		reached[0][1556] = 1;
		if (!(((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: hw[((me*2)+j)] = 0(0, 1557, 1635) */
		reached[0][1557] = 1;
		(trpt+1)->bup.oval = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 1561, 1635) */
		reached[0][1561] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 542: // STATE 1562 - protocol.pml:179 - [((((ex[((me*2)+j)]&&!(dec[((me*2)+j)]))&&anyb[((me*2)+j)])&&(bbid[((me*2)+j)]==x)))] (1631:0:2 - 1)
		IfNotBlocked
		reached[0][1562] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))&&((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: bfrom[((me*2)+j)] = 0(1631, 1563, 1631) */
		reached[0][1563] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(1631, 1564, 1631) */
		reached[0][1564] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 543: // STATE 1565 - protocol.pml:183 - [((bsent[((me*2)+j)]&&((cand[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1565] = 1;
		if (!((((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 544: // STATE 1566 - protocol.pml:293 - [(broken[me])] (1609:0:4 - 1)
		IfNotBlocked
		reached[0][1566] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(1609, 1567, 1609) */
		reached[0][1567] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1609, 1586, 1609) */
		reached[0][1586] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1609, 1588, 1609) */
		reached[0][1588] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1609, 1589, 1609) */
		reached[0][1589] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1609, 1590, 1609) */
		reached[0][1590] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 545: // STATE 1569 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (1609:0:4 - 1)
		IfNotBlocked
		reached[0][1569] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+j)])) -> (0) : (3) )(1609, 1570, 1609) */
		reached[0][1570] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1609, 1584, 1609) */
		reached[0][1584] = 1;
		;
		/* merge: .(goto)(1609, 1586, 1609) */
		reached[0][1586] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1609, 1588, 1609) */
		reached[0][1588] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1609, 1589, 1609) */
		reached[0][1589] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1609, 1590, 1609) */
		reached[0][1590] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 546: // STATE 1572 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (1609:0:4 - 1)
		IfNotBlocked
		reached[0][1572] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(1609, 1573, 1609) */
		reached[0][1573] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1609, 1582, 1609) */
		reached[0][1582] = 1;
		;
		/* merge: .(goto)(1609, 1584, 1609) */
		reached[0][1584] = 1;
		;
		/* merge: .(goto)(1609, 1586, 1609) */
		reached[0][1586] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1609, 1588, 1609) */
		reached[0][1588] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1609, 1589, 1609) */
		reached[0][1589] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1609, 1590, 1609) */
		reached[0][1590] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 547: // STATE 1574 - protocol.pml:301 - [((hloc[me]!=0))] (1609:0:4 - 1)
		IfNotBlocked
		reached[0][1574] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(1609, 1575, 1609) */
		reached[0][1575] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1609, 1582, 1609) */
		reached[0][1582] = 1;
		;
		/* merge: .(goto)(1609, 1584, 1609) */
		reached[0][1584] = 1;
		;
		/* merge: .(goto)(1609, 1586, 1609) */
		reached[0][1586] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1609, 1588, 1609) */
		reached[0][1588] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1609, 1589, 1609) */
		reached[0][1589] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1609, 1590, 1609) */
		reached[0][1590] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 548: // STATE 1577 - protocol.pml:302 - [cost = 1] (0:1609:4 - 1)
		IfNotBlocked
		reached[0][1577] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1609, 1580, 1609) */
		reached[0][1580] = 1;
		;
		/* merge: .(goto)(1609, 1582, 1609) */
		reached[0][1582] = 1;
		;
		/* merge: .(goto)(1609, 1584, 1609) */
		reached[0][1584] = 1;
		;
		/* merge: .(goto)(1609, 1586, 1609) */
		reached[0][1586] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1609, 1588, 1609) */
		reached[0][1588] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1609, 1589, 1609) */
		reached[0][1589] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1609, 1590, 1609) */
		reached[0][1590] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 549: // STATE 1578 - protocol.pml:302 - [cost = 2] (0:1609:4 - 1)
		IfNotBlocked
		reached[0][1578] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1609, 1580, 1609) */
		reached[0][1580] = 1;
		;
		/* merge: .(goto)(1609, 1582, 1609) */
		reached[0][1582] = 1;
		;
		/* merge: .(goto)(1609, 1584, 1609) */
		reached[0][1584] = 1;
		;
		/* merge: .(goto)(1609, 1586, 1609) */
		reached[0][1586] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1609, 1588, 1609) */
		reached[0][1588] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1609, 1589, 1609) */
		reached[0][1589] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1609, 1590, 1609) */
		reached[0][1590] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 550: // STATE 1588 - protocol.pml:311 - [bsent[((me*2)+j)] = 1] (0:1609:3 - 10)
		IfNotBlocked
		reached[0][1588] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1609, 1589, 1609) */
		reached[0][1589] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1609, 1590, 1609) */
		reached[0][1590] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 551: // STATE 1591 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1591] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 552: // STATE 1592 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+j)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1592] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 553: // STATE 1593 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (1595:0:0 - 1)
		IfNotBlocked
		reached[0][1593] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 1594, 1595) */
		reached[0][1594] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 554: // STATE 1595 - protocol.pml:122 - [link[((me*6)+i)]!4,j,cost] (1609:0:2 - 1)
		IfNotBlocked
		reached[0][1595] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->j)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, ((int)((P0 *)_this)->j), ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(1609, 1596, 1609) */
		reached[0][1596] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(1609, 1600, 1609) */
		reached[0][1600] = 1;
		;
		/* merge: .(goto)(1609, 1605, 1609) */
		reached[0][1605] = 1;
		;
		/* merge: i = (i+1)(1609, 1606, 1609) */
		reached[0][1606] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 555: // STATE 1598 - protocol.pml:124 - [(1)] (1609:0:1 - 1)
		IfNotBlocked
		reached[0][1598] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1609, 1600, 1609) */
		reached[0][1600] = 1;
		;
		/* merge: .(goto)(1609, 1605, 1609) */
		reached[0][1605] = 1;
		;
		/* merge: i = (i+1)(1609, 1606, 1609) */
		reached[0][1606] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 556: // STATE 1603 - protocol.pml:316 - [(1)] (1609:0:1 - 1)
		IfNotBlocked
		reached[0][1603] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1609, 1605, 1609) */
		reached[0][1605] = 1;
		;
		/* merge: i = (i+1)(1609, 1606, 1609) */
		reached[0][1606] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 557: // STATE 1606 - protocol.pml:316 - [i = (i+1)] (0:1609:1 - 5)
		IfNotBlocked
		reached[0][1606] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1610, 1609) */
		reached[0][1610] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 558: // STATE 1612 - protocol.pml:273 - [ex[((me*2)+j)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1612] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 559: // STATE 1613 - protocol.pml:275 - [((dec[((me*2)+j)]||((bfrom[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1613] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 560: // STATE 1614 - protocol.pml:275 - [(1)] (1642:0:1 - 1)
		IfNotBlocked
		reached[0][1614] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1642, 1626, 1642) */
		reached[0][1626] = 1;
		;
		/* merge: .(goto)(1642, 1632, 1642) */
		reached[0][1632] = 1;
		;
		/* merge: .(goto)(1642, 1636, 1642) */
		reached[0][1636] = 1;
		;
		/* merge: .(goto)(1642, 1638, 1642) */
		reached[0][1638] = 1;
		;
		/* merge: j = (j+1)(1642, 1639, 1642) */
		reached[0][1639] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 561: // STATE 1616 - protocol.pml:277 - [bfrom[((me*2)+j)] = (bfrom[((me*2)+j)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1616] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 562: // STATE 1617 - protocol.pml:280 - [(((!(anyb[((me*2)+j)])||(cost<bcost[((me*2)+j)]))||((cost==bcost[((me*2)+j)])&&(me<bbid[((me*2)+j)]))))] (1642:0:4 - 1)
		IfNotBlocked
		reached[0][1617] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+j)] = 1(1642, 1618, 1642) */
		reached[0][1618] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = cost(1642, 1619, 1642) */
		reached[0][1619] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = me(1642, 1620, 1642) */
		reached[0][1620] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(1642, 1624, 1642) */
		reached[0][1624] = 1;
		;
		/* merge: .(goto)(1642, 1626, 1642) */
		reached[0][1626] = 1;
		;
		/* merge: .(goto)(1642, 1632, 1642) */
		reached[0][1632] = 1;
		;
		/* merge: .(goto)(1642, 1636, 1642) */
		reached[0][1636] = 1;
		;
		/* merge: .(goto)(1642, 1638, 1642) */
		reached[0][1638] = 1;
		;
		/* merge: j = (j+1)(1642, 1639, 1642) */
		reached[0][1639] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 10 */
	case 563: // STATE 1622 - protocol.pml:284 - [(1)] (1642:0:1 - 1)
		IfNotBlocked
		reached[0][1622] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1642, 1624, 1642) */
		reached[0][1624] = 1;
		;
		/* merge: .(goto)(1642, 1626, 1642) */
		reached[0][1626] = 1;
		;
		/* merge: .(goto)(1642, 1632, 1642) */
		reached[0][1632] = 1;
		;
		/* merge: .(goto)(1642, 1636, 1642) */
		reached[0][1636] = 1;
		;
		/* merge: .(goto)(1642, 1638, 1642) */
		reached[0][1638] = 1;
		;
		/* merge: j = (j+1)(1642, 1639, 1642) */
		reached[0][1639] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 564: // STATE 1630 - protocol.pml:184 - [(1)] (1642:0:1 - 1)
		IfNotBlocked
		reached[0][1630] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1642, 1632, 1642) */
		reached[0][1632] = 1;
		;
		/* merge: .(goto)(1642, 1636, 1642) */
		reached[0][1636] = 1;
		;
		/* merge: .(goto)(1642, 1638, 1642) */
		reached[0][1638] = 1;
		;
		/* merge: j = (j+1)(1642, 1639, 1642) */
		reached[0][1639] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 565: // STATE 1634 - protocol.pml:186 - [(1)] (1642:0:1 - 1)
		IfNotBlocked
		reached[0][1634] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1642, 1636, 1642) */
		reached[0][1636] = 1;
		;
		/* merge: .(goto)(1642, 1638, 1642) */
		reached[0][1638] = 1;
		;
		/* merge: j = (j+1)(1642, 1639, 1642) */
		reached[0][1639] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 566: // STATE 1639 - protocol.pml:189 - [j = (j+1)] (0:1642:1 - 11)
		IfNotBlocked
		reached[0][1639] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1643, 1642) */
		reached[0][1643] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 567: // STATE 1646 - protocol.pml:192 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1646] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1648, 2997) */
		reached[0][1648] = 1;
		;
		/* merge: .(goto)(2997, 1650, 2997) */
		reached[0][1650] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 568: // STATE 1829 - protocol.pml:435 - [.(goto)] (0:2997:0 - 5)
		IfNotBlocked
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 569: // STATE 1652 - protocol.pml:430 - [((k==REQ))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1652] = 1;
		if (!((((P0 *)_this)->k==5)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 570: // STATE 1653 - protocol.pml:325 - [((broken[me]||(((x>>((me/2)-1))&1)==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1653] = 1;
		if (!((((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])||(((((int)((P0 *)_this)->x)>>((((int)((P0 *)_this)->me)/2)-1))&1)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 571: // STATE 1656 - protocol.pml:328 - [((((ex[((me*2)+4)]&&dec[((me*2)+4)])&&hw[((me*2)+4)])&&(y==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1656] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]))&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]))&&(((int)((P0 *)_this)->y)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 572: // STATE 1658 - protocol.pml:329 - [((ex[((me*2)+4)]&&dec[((me*2)+4)]))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1658] = 1;
		if (!((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 573: // STATE 1659 - protocol.pml:266 - [ex[((me*2)+4)] = 0] (0:1758:13 - 1)
		IfNotBlocked
		reached[0][1659] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+4)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+4)] = 0(1758, 1660, 1758) */
		reached[0][1660] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+4)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+4)] = 0(1758, 1661, 1758) */
		reached[0][1661] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+4)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+4)] = 0(1758, 1662, 1758) */
		reached[0][1662] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+4)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+4)] = 0(1758, 1663, 1758) */
		reached[0][1663] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+4)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+4)] = 0(1758, 1664, 1758) */
		reached[0][1664] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+4)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+4)] = 0(1758, 1665, 1758) */
		reached[0][1665] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+4)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+4)] = 0(1758, 1666, 1758) */
		reached[0][1666] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+4)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+4)] = 0(1758, 1667, 1758) */
		reached[0][1667] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+4)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+4)] = 0(1758, 1668, 1758) */
		reached[0][1668] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+4)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+4)] = 0(1758, 1669, 1758) */
		reached[0][1669] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+4)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+4)] = 0(1758, 1670, 1758) */
		reached[0][1670] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+4)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: .(goto)(1758, 1675, 1758) */
		reached[0][1675] = 1;
		;
		/* merge: ex[((me*2)+4)] = 1(1758, 1676, 1758) */
		reached[0][1676] = 1;
		(trpt+1)->bup.ovals[12] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+4)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 13 */
	case 574: // STATE 1673 - protocol.pml:330 - [(1)] (1758:0:1 - 1)
		IfNotBlocked
		reached[0][1673] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1758, 1675, 1758) */
		reached[0][1675] = 1;
		;
		/* merge: ex[((me*2)+4)] = 1(1758, 1676, 1758) */
		reached[0][1676] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+4)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 575: // STATE 1676 - protocol.pml:332 - [ex[((me*2)+4)] = 1] (0:1758:1 - 3)
		IfNotBlocked
		reached[0][1676] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+4)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 576: // STATE 1677 - protocol.pml:334 - [(bsent[((me*2)+4)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1677] = 1;
		if (!(((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 577: // STATE 1680 - protocol.pml:336 - [hreq[((me*2)+4)] = 1] (0:1692:2 - 1)
		IfNotBlocked
		reached[0][1680] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+4)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: i = 2(1692, 1681, 1692) */
		reached[0][1681] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1693, 1692) */
		reached[0][1693] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 578: // STATE 1682 - protocol.pml:339 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1682] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 579: // STATE 1683 - protocol.pml:340 - [((((i>=2)&&(((i/2)-1)==((me/2)-1)))&&!(kf[((me*6)+i)])))] (1692:0:2 - 1)
		IfNotBlocked
		reached[0][1683] = 1;
		if (!((((((int)((P0 *)_this)->i)>=2)&&(((((int)((P0 *)_this)->i)/2)-1)==((((int)((P0 *)_this)->me)/2)-1)))&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		/* merge: cand[((me*2)+4)] = (cand[((me*2)+4)]|(1<<i))(1692, 1684, 1692) */
		reached[0][1684] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+4), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ])|(1<<((int)((P0 *)_this)->i)));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+4)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: .(goto)(1692, 1688, 1692) */
		reached[0][1688] = 1;
		;
		/* merge: i = (i+1)(1692, 1689, 1692) */
		reached[0][1689] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1693, 1692) */
		reached[0][1693] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 580: // STATE 1686 - protocol.pml:341 - [(1)] (1692:0:1 - 1)
		IfNotBlocked
		reached[0][1686] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1692, 1688, 1692) */
		reached[0][1688] = 1;
		;
		/* merge: i = (i+1)(1692, 1689, 1692) */
		reached[0][1689] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1693, 1692) */
		reached[0][1693] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 581: // STATE 1689 - protocol.pml:342 - [i = (i+1)] (0:1692:1 - 3)
		IfNotBlocked
		reached[0][1689] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1693, 1692) */
		reached[0][1693] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 582: // STATE 1695 - protocol.pml:293 - [(broken[me])] (1738:0:4 - 1)
		IfNotBlocked
		reached[0][1695] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(1738, 1696, 1738) */
		reached[0][1696] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1738, 1715, 1738) */
		reached[0][1715] = 1;
		;
		/* merge: bsent[((me*2)+4)] = 1(1738, 1717, 1738) */
		reached[0][1717] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+4)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+4)] = (cost==0)(1738, 1718, 1738) */
		reached[0][1718] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+4)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: i = 2(1738, 1719, 1738) */
		reached[0][1719] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 583: // STATE 1698 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (1738:0:4 - 1)
		IfNotBlocked
		reached[0][1698] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+4)])) -> (0) : (3) )(1738, 1699, 1738) */
		reached[0][1699] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1738, 1713, 1738) */
		reached[0][1713] = 1;
		;
		/* merge: .(goto)(1738, 1715, 1738) */
		reached[0][1715] = 1;
		;
		/* merge: bsent[((me*2)+4)] = 1(1738, 1717, 1738) */
		reached[0][1717] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+4)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+4)] = (cost==0)(1738, 1718, 1738) */
		reached[0][1718] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+4)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: i = 2(1738, 1719, 1738) */
		reached[0][1719] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 584: // STATE 1701 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (1738:0:4 - 1)
		IfNotBlocked
		reached[0][1701] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(1738, 1702, 1738) */
		reached[0][1702] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1738, 1711, 1738) */
		reached[0][1711] = 1;
		;
		/* merge: .(goto)(1738, 1713, 1738) */
		reached[0][1713] = 1;
		;
		/* merge: .(goto)(1738, 1715, 1738) */
		reached[0][1715] = 1;
		;
		/* merge: bsent[((me*2)+4)] = 1(1738, 1717, 1738) */
		reached[0][1717] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+4)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+4)] = (cost==0)(1738, 1718, 1738) */
		reached[0][1718] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+4)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: i = 2(1738, 1719, 1738) */
		reached[0][1719] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 585: // STATE 1703 - protocol.pml:301 - [((hloc[me]!=0))] (1738:0:4 - 1)
		IfNotBlocked
		reached[0][1703] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(1738, 1704, 1738) */
		reached[0][1704] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1738, 1711, 1738) */
		reached[0][1711] = 1;
		;
		/* merge: .(goto)(1738, 1713, 1738) */
		reached[0][1713] = 1;
		;
		/* merge: .(goto)(1738, 1715, 1738) */
		reached[0][1715] = 1;
		;
		/* merge: bsent[((me*2)+4)] = 1(1738, 1717, 1738) */
		reached[0][1717] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+4)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+4)] = (cost==0)(1738, 1718, 1738) */
		reached[0][1718] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+4)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: i = 2(1738, 1719, 1738) */
		reached[0][1719] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 586: // STATE 1706 - protocol.pml:302 - [cost = 1] (0:1738:4 - 1)
		IfNotBlocked
		reached[0][1706] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1738, 1709, 1738) */
		reached[0][1709] = 1;
		;
		/* merge: .(goto)(1738, 1711, 1738) */
		reached[0][1711] = 1;
		;
		/* merge: .(goto)(1738, 1713, 1738) */
		reached[0][1713] = 1;
		;
		/* merge: .(goto)(1738, 1715, 1738) */
		reached[0][1715] = 1;
		;
		/* merge: bsent[((me*2)+4)] = 1(1738, 1717, 1738) */
		reached[0][1717] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+4)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+4)] = (cost==0)(1738, 1718, 1738) */
		reached[0][1718] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+4)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: i = 2(1738, 1719, 1738) */
		reached[0][1719] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 587: // STATE 1707 - protocol.pml:302 - [cost = 2] (0:1738:4 - 1)
		IfNotBlocked
		reached[0][1707] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1738, 1709, 1738) */
		reached[0][1709] = 1;
		;
		/* merge: .(goto)(1738, 1711, 1738) */
		reached[0][1711] = 1;
		;
		/* merge: .(goto)(1738, 1713, 1738) */
		reached[0][1713] = 1;
		;
		/* merge: .(goto)(1738, 1715, 1738) */
		reached[0][1715] = 1;
		;
		/* merge: bsent[((me*2)+4)] = 1(1738, 1717, 1738) */
		reached[0][1717] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+4)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+4)] = (cost==0)(1738, 1718, 1738) */
		reached[0][1718] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+4)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: i = 2(1738, 1719, 1738) */
		reached[0][1719] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 588: // STATE 1717 - protocol.pml:311 - [bsent[((me*2)+4)] = 1] (0:1738:3 - 10)
		IfNotBlocked
		reached[0][1717] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+4)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+4)] = (cost==0)(1738, 1718, 1738) */
		reached[0][1718] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+4)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: i = 2(1738, 1719, 1738) */
		reached[0][1719] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 589: // STATE 1720 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1720] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 590: // STATE 1721 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+4)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1721] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 591: // STATE 1722 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (1724:0:0 - 1)
		IfNotBlocked
		reached[0][1722] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 1723, 1724) */
		reached[0][1723] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 592: // STATE 1724 - protocol.pml:122 - [link[((me*6)+i)]!4,4,cost] (1738:0:2 - 1)
		IfNotBlocked
		reached[0][1724] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, 4, ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(1738, 1725, 1738) */
		reached[0][1725] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(1738, 1729, 1738) */
		reached[0][1729] = 1;
		;
		/* merge: .(goto)(1738, 1734, 1738) */
		reached[0][1734] = 1;
		;
		/* merge: i = (i+1)(1738, 1735, 1738) */
		reached[0][1735] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 593: // STATE 1727 - protocol.pml:124 - [(1)] (1738:0:1 - 1)
		IfNotBlocked
		reached[0][1727] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1738, 1729, 1738) */
		reached[0][1729] = 1;
		;
		/* merge: .(goto)(1738, 1734, 1738) */
		reached[0][1734] = 1;
		;
		/* merge: i = (i+1)(1738, 1735, 1738) */
		reached[0][1735] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 594: // STATE 1732 - protocol.pml:316 - [(1)] (1738:0:1 - 1)
		IfNotBlocked
		reached[0][1732] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1738, 1734, 1738) */
		reached[0][1734] = 1;
		;
		/* merge: i = (i+1)(1738, 1735, 1738) */
		reached[0][1735] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 595: // STATE 1735 - protocol.pml:316 - [i = (i+1)] (0:1738:1 - 5)
		IfNotBlocked
		reached[0][1735] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1739, 1738) */
		reached[0][1739] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 596: // STATE 1741 - protocol.pml:273 - [ex[((me*2)+4)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1741] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+4)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 597: // STATE 1742 - protocol.pml:275 - [((dec[((me*2)+4)]||((bfrom[((me*2)+4)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1742] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 598: // STATE 1745 - protocol.pml:277 - [bfrom[((me*2)+4)] = (bfrom[((me*2)+4)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1745] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+4), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+4)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 599: // STATE 1746 - protocol.pml:280 - [(((!(anyb[((me*2)+4)])||(cost<bcost[((me*2)+4)]))||((cost==bcost[((me*2)+4)])&&(me<bbid[((me*2)+4)]))))] (1762:0:3 - 1)
		IfNotBlocked
		reached[0][1746] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+4)] = 1(1762, 1747, 1762) */
		reached[0][1747] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+4), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+4)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+4)] = cost(1762, 1748, 1762) */
		reached[0][1748] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+4), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+4)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+4)] = me(1762, 1749, 1762) */
		reached[0][1749] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+4), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+4)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+4), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 1753, 1762) */
		reached[0][1753] = 1;
		;
		/* merge: .(goto)(0, 1755, 1762) */
		reached[0][1755] = 1;
		;
		/* merge: .(goto)(0, 1759, 1762) */
		reached[0][1759] = 1;
		;
		/* merge: .(goto)(0, 1761, 1762) */
		reached[0][1761] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 600: // STATE 1762 - protocol.pml:348 - [(1)] (2997:0:0 - 11)
		IfNotBlocked
		reached[0][1762] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 601: // STATE 1764 - protocol.pml:431 - [((k==BID))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1764] = 1;
		if (!((((P0 *)_this)->k==4)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 602: // STATE 1765 - protocol.pml:273 - [ex[((me*2)+x)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1765] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:x)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 603: // STATE 1766 - protocol.pml:275 - [((dec[((me*2)+x)]||((bfrom[((me*2)+x)]>>4)&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1766] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])>>4)&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 604: // STATE 1767 - protocol.pml:275 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1767] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1779, 2997) */
		reached[0][1779] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 605: // STATE 1779 - protocol.pml:287 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][1779] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 606: // STATE 1769 - protocol.pml:277 - [bfrom[((me*2)+x)] = (bfrom[((me*2)+x)]|(1<<4))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1769] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])|(1<<4));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:x)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 607: // STATE 1770 - protocol.pml:280 - [(((!(anyb[((me*2)+x)])||(y<bcost[((me*2)+x)]))||((y==bcost[((me*2)+x)])&&(4<bbid[((me*2)+x)]))))] (2997:0:3 - 1)
		IfNotBlocked
		reached[0][1770] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))||(((int)((P0 *)_this)->y)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))||((((int)((P0 *)_this)->y)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))&&(4<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+x)] = 1(2997, 1771, 2997) */
		reached[0][1771] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:x)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+x)] = y(2997, 1772, 2997) */
		reached[0][1772] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = ((int)((P0 *)_this)->y);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:x)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+x)] = 4(2997, 1773, 2997) */
		reached[0][1773] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 4;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:x)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 1777, 2997) */
		reached[0][1777] = 1;
		;
		/* merge: .(goto)(2997, 1779, 2997) */
		reached[0][1779] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 608: // STATE 1775 - protocol.pml:284 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1775] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1777, 2997) */
		reached[0][1777] = 1;
		;
		/* merge: .(goto)(2997, 1779, 2997) */
		reached[0][1779] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 609: // STATE 1781 - protocol.pml:432 - [((k==REPLY))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1781] = 1;
		if (!((((P0 *)_this)->k==3)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 610: // STATE 1782 - protocol.pml:231 - [(kf[((me*6)+4)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1782] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+4), 36) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 611: // STATE 1783 - protocol.pml:231 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1783] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1811, 2997) */
		reached[0][1811] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 612: // STATE 1811 - protocol.pml:245 - [.(goto)] (0:2997:0 - 10)
		IfNotBlocked
		reached[0][1811] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 613: // STATE 1784 - protocol.pml:232 - [((!(ractive[me])||(((rreplied[me]>>y)&1)&&(rhelper[((me*2)+y)]!=4))))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1784] = 1;
		if (!(( !(((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))||(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ])!=4)))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 614: // STATE 1785 - protocol.pml:236 - [((ractive[me]&&rinside[me]))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1785] = 1;
		if (!((((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ])&&((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ]))))
			continue;
		/* merge: rextra[me] = (rextra[me]|(1<<4))(2997, 1786, 2997) */
		reached[0][1786] = 1;
		(trpt+1)->bup.oval = ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<4));
#ifdef VAR_RANGES
		logval("rextra[Agent:me]", ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 1798, 2997) */
		reached[0][1798] = 1;
		;
		/* merge: .(goto)(2997, 1811, 2997) */
		reached[0][1811] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 615: // STATE 1788 - protocol.pml:120 - [(!(kc[((me*6)+4)]))] (1790:0:0 - 1)
		IfNotBlocked
		reached[0][1788] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+4), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+4)]))(0, 1789, 1790) */
		reached[0][1789] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+4), 36) ])), "(!q_full(link[((me*6)+4)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 616: // STATE 1790 - protocol.pml:122 - [link[((me*6)+4)]!2,me,0] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1790] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+4), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+4), 36) ]);
		sprintf(simtmp, "%d", 2); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->me)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+4), 36) ], 0, 2, ((int)((P0 *)_this)->me), 0, 3);
		/* merge: inq[4] = (inq[4]+1)(2997, 1791, 2997) */
		reached[0][1791] = 1;
		(trpt+1)->bup.oval = ((int)now.inq[4]);
		now.inq[4] = (((int)now.inq[4])+1);
#ifdef VAR_RANGES
		logval("inq[4]", ((int)now.inq[4]));
#endif
		;
		/* merge: .(goto)(2997, 1795, 2997) */
		reached[0][1795] = 1;
		;
		/* merge: .(goto)(2997, 1798, 2997) */
		reached[0][1798] = 1;
		;
		/* merge: .(goto)(2997, 1811, 2997) */
		reached[0][1811] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 617: // STATE 1793 - protocol.pml:124 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1793] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1795, 2997) */
		reached[0][1795] = 1;
		;
		/* merge: .(goto)(2997, 1798, 2997) */
		reached[0][1798] = 1;
		;
		/* merge: .(goto)(2997, 1811, 2997) */
		reached[0][1811] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 618: // STATE 1799 - protocol.pml:239 - [(((rreplied[me]>>y)&1))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1799] = 1;
		if (!(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 619: // STATE 1800 - protocol.pml:239 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1800] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1811, 2997) */
		reached[0][1811] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 620: // STATE 1802 - protocol.pml:241 - [rreplied[me] = (rreplied[me]|(1<<y))] (0:1808:2 - 1)
		IfNotBlocked
		reached[0][1802] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<((int)((P0 *)_this)->y)));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: rhelper[((me*2)+y)] = 4(1808, 1803, 1808) */
		reached[0][1803] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]);
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = 4;
#ifdef VAR_RANGES
		logval("rhelper[((Agent:me*2)+Agent:y)]", ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 621: // STATE 1804 - protocol.pml:243 - [((rreplied[me]==3))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1804] = 1;
		if (!((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])==3)))
			continue;
		/* merge: answered[me] = 1(2997, 1805, 2997) */
		reached[0][1805] = 1;
		(trpt+1)->bup.oval = ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.answered[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("answered[Agent:me]", ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 1809, 2997) */
		reached[0][1809] = 1;
		;
		/* merge: .(goto)(2997, 1811, 2997) */
		reached[0][1811] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 622: // STATE 1807 - protocol.pml:243 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1807] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1809, 2997) */
		reached[0][1809] = 1;
		;
		/* merge: .(goto)(2997, 1811, 2997) */
		reached[0][1811] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 623: // STATE 1813 - protocol.pml:433 - [((k==CONFIRM))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1813] = 1;
		if (!((((P0 *)_this)->k==2)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 624: // STATE 1814 - protocol.pml:418 - [(served[((me*2)+x)])] (1821:0:2 - 1)
		IfNotBlocked
		reached[0][1814] = 1;
		if (!(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))
			continue;
		/* merge: served[((me*2)+x)] = 0(1821, 1815, 1821) */
		reached[0][1815] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(1821, 1816, 1821) */
		reached[0][1816] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 625: // STATE 1817 - protocol.pml:421 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][1817] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(2997, 1818, 2997) */
		reached[0][1818] = 1;
		(trpt+1)->bup.oval = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2997, 1822, 2997) */
		reached[0][1822] = 1;
		;
		/* merge: .(goto)(2997, 1826, 2997) */
		reached[0][1826] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 626: // STATE 1820 - protocol.pml:421 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1820] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1822, 2997) */
		reached[0][1822] = 1;
		;
		/* merge: .(goto)(2997, 1826, 2997) */
		reached[0][1826] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 627: // STATE 1826 - protocol.pml:424 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][1826] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 628: // STATE 1824 - protocol.pml:422 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1824] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1826, 2997) */
		reached[0][1826] = 1;
		;
		/* merge: .(goto)(2997, 1829, 2997) */
		reached[0][1829] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 629: // STATE 1832 - protocol.pml:481 - [link[((5*6)+me)]?k,x,y] (2196:0:4 - 1)
		reached[0][1832] = 1;
		if (q_len(now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ]) == 0) continue;

		XX=1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((P0 *)_this)->k;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->x);
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->y);
		;
		((P0 *)_this)->k = qrecv(now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, 0);
#ifdef VAR_RANGES
		logval("Agent:k", ((P0 *)_this)->k);
#endif
		;
		((P0 *)_this)->x = qrecv(now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, 0);
#ifdef VAR_RANGES
		logval("Agent:x", ((int)((P0 *)_this)->x));
#endif
		;
		((P0 *)_this)->y = qrecv(now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, 1);
#ifdef VAR_RANGES
		logval("Agent:y", ((int)((P0 *)_this)->y));
#endif
		;
		
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[32];
			sprintf(simvals, "%d?", now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ]);
		sprintf(simtmp, "%d", ((P0 *)_this)->k); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->x)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->y)); strcat(simvals, simtmp);		}
#endif
		;
		/* merge: inq[me] = (inq[me]-1)(0, 1833, 2196) */
		reached[0][1833] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.inq[ Index(((P0 *)_this)->me, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ])-1);
#ifdef VAR_RANGES
		logval("inq[Agent:me]", ((int)now.inq[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 4; goto P999; /* 1 */
	case 630: // STATE 1834 - protocol.pml:429 - [((k==WARN))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1834] = 1;
		if (!((((P0 *)_this)->k==1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 631: // STATE 1835 - protocol.pml:131 - [(kf[((me*6)+x)])] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1835] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ])))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 632: // STATE 1836 - protocol.pml:131 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1836] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2016, 2997) */
		reached[0][2016] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 633: // STATE 2016 - protocol.pml:195 - [.(goto)] (0:2997:0 - 11)
		IfNotBlocked
		reached[0][2016] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 634: // STATE 1838 - protocol.pml:133 - [kf[((me*6)+x)] = 1] (0:2013:2 - 1)
		IfNotBlocked
		reached[0][1838] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = 1;
#ifdef VAR_RANGES
		logval("kf[((Agent:me*6)+Agent:x)]", ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		/* merge: kc[((me*6)+x)] = (y==M_CRASH)(2013, 1839, 2013) */
		reached[0][1839] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]);
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = (((int)((P0 *)_this)->y)==6);
#ifdef VAR_RANGES
		logval("kc[((Agent:me*6)+Agent:x)]", ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->x)), 36) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 635: // STATE 1840 - protocol.pml:136 - [((((me<2)&&ractive[me])&&!(rinside[me])))] (1852:0:1 - 1)
		IfNotBlocked
		reached[0][1840] = 1;
		if (!((((((int)((P0 *)_this)->me)<2)&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&& !(((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ])))))
			continue;
		/* merge: j = 0(0, 1841, 1852) */
		reached[0][1841] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1853, 1852) */
		reached[0][1853] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 636: // STATE 1842 - protocol.pml:140 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1842] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 637: // STATE 1843 - protocol.pml:142 - [((((rreplied[me]>>j)&1)&&(rhelper[((me*2)+j)]==x)))] (1852:0:2 - 1)
		IfNotBlocked
		reached[0][1843] = 1;
		if (!((((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->j))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 4) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: rreplied[me] = (rreplied[me]&~((1<<j)))(1852, 1844, 1852) */
		reached[0][1844] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])& ~((1<<((int)((P0 *)_this)->j))));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(1852, 1848, 1852) */
		reached[0][1848] = 1;
		;
		/* merge: j = (j+1)(1852, 1849, 1852) */
		reached[0][1849] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1853, 1852) */
		reached[0][1853] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 638: // STATE 1846 - protocol.pml:144 - [(1)] (1852:0:1 - 1)
		IfNotBlocked
		reached[0][1846] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1852, 1848, 1852) */
		reached[0][1848] = 1;
		;
		/* merge: j = (j+1)(1852, 1849, 1852) */
		reached[0][1849] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1853, 1852) */
		reached[0][1853] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 639: // STATE 1849 - protocol.pml:146 - [j = (j+1)] (0:1852:1 - 3)
		IfNotBlocked
		reached[0][1849] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 1853, 1852) */
		reached[0][1853] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 640: // STATE 1855 - protocol.pml:150 - [(((x>=2)&&(((3&~(rreplied[me]))>>((x/2)-1))&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1855] = 1;
		if (!(((((int)((P0 *)_this)->x)>=2)&&(((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))>>((((int)((P0 *)_this)->x)/2)-1))&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 641: // STATE 1856 - protocol.pml:211 - [chi = ( (1) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1856] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (1) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 642: // STATE 1857 - protocol.pml:213 - [(1)] (1882:0:2 - 1)
		IfNotBlocked
		reached[0][1857] = 1;
		if (!(1))
			continue;
		/* merge: rresends[me] = 1(1882, 1858, 1882) */
		reached[0][1858] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(1882, 1862, 1882) */
		reached[0][1862] = 1;
		;
		/* merge: i = 2(1882, 1863, 1882) */
		reached[0][1863] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1883, 1882) */
		reached[0][1883] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 643: // STATE 1860 - protocol.pml:214 - [requested[me] = 1] (0:1882:2 - 1)
		IfNotBlocked
		reached[0][1860] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(1882, 1862, 1882) */
		reached[0][1862] = 1;
		;
		/* merge: i = 2(1882, 1863, 1882) */
		reached[0][1863] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1883, 1882) */
		reached[0][1883] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 644: // STATE 1863 - protocol.pml:216 - [i = 2] (0:1882:1 - 3)
		IfNotBlocked
		reached[0][1863] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1883, 1882) */
		reached[0][1883] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 645: // STATE 1864 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1864] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 646: // STATE 1865 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1865] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 647: // STATE 1866 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (1868:0:0 - 1)
		IfNotBlocked
		reached[0][1866] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 1867, 1868) */
		reached[0][1867] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 648: // STATE 1868 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (1882:0:2 - 1)
		IfNotBlocked
		reached[0][1868] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(1882, 1869, 1882) */
		reached[0][1869] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(1882, 1873, 1882) */
		reached[0][1873] = 1;
		;
		/* merge: .(goto)(1882, 1878, 1882) */
		reached[0][1878] = 1;
		;
		/* merge: i = (i+1)(1882, 1879, 1882) */
		reached[0][1879] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1883, 1882) */
		reached[0][1883] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 649: // STATE 1871 - protocol.pml:124 - [(1)] (1882:0:1 - 1)
		IfNotBlocked
		reached[0][1871] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1882, 1873, 1882) */
		reached[0][1873] = 1;
		;
		/* merge: .(goto)(1882, 1878, 1882) */
		reached[0][1878] = 1;
		;
		/* merge: i = (i+1)(1882, 1879, 1882) */
		reached[0][1879] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1883, 1882) */
		reached[0][1883] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 650: // STATE 1876 - protocol.pml:221 - [(1)] (1882:0:1 - 1)
		IfNotBlocked
		reached[0][1876] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1882, 1878, 1882) */
		reached[0][1878] = 1;
		;
		/* merge: i = (i+1)(1882, 1879, 1882) */
		reached[0][1879] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1883, 1882) */
		reached[0][1883] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 651: // STATE 1879 - protocol.pml:223 - [i = (i+1)] (0:1882:1 - 5)
		IfNotBlocked
		reached[0][1879] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1883, 1882) */
		reached[0][1883] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 652: // STATE 1887 - protocol.pml:151 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][1887] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 1889, 2997) */
		reached[0][1889] = 1;
		;
		/* merge: .(goto)(2997, 2014, 2997) */
		reached[0][2014] = 1;
		;
		/* merge: .(goto)(2997, 2016, 2997) */
		reached[0][2016] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 653: // STATE 1890 - protocol.pml:153 - [((me>=2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1890] = 1;
		if (!((((int)((P0 *)_this)->me)>=2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 654: // STATE 1891 - protocol.pml:156 - [(((x<2)&&served[((me*2)+x)]))] (1898:0:2 - 1)
		IfNotBlocked
		reached[0][1891] = 1;
		if (!(((((int)((P0 *)_this)->x)<2)&&((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))
			continue;
		/* merge: served[((me*2)+x)] = 0(1898, 1892, 1898) */
		reached[0][1892] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(1898, 1893, 1898) */
		reached[0][1893] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 655: // STATE 1894 - protocol.pml:160 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (2008:0:2 - 1)
		IfNotBlocked
		reached[0][1894] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(2008, 1895, 2008) */
		reached[0][1895] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2008, 1899, 2008) */
		reached[0][1899] = 1;
		;
		/* merge: .(goto)(2008, 1903, 2008) */
		reached[0][1903] = 1;
		;
		/* merge: j = 0(2008, 1904, 2008) */
		reached[0][1904] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 656: // STATE 1897 - protocol.pml:161 - [(1)] (2008:0:1 - 1)
		IfNotBlocked
		reached[0][1897] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2008, 1899, 2008) */
		reached[0][1899] = 1;
		;
		/* merge: .(goto)(2008, 1903, 2008) */
		reached[0][1903] = 1;
		;
		/* merge: j = 0(2008, 1904, 2008) */
		reached[0][1904] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 657: // STATE 1901 - protocol.pml:163 - [(1)] (2008:0:1 - 1)
		IfNotBlocked
		reached[0][1901] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2008, 1903, 2008) */
		reached[0][1903] = 1;
		;
		/* merge: j = 0(2008, 1904, 2008) */
		reached[0][1904] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 658: // STATE 1904 - protocol.pml:167 - [j = 0] (0:2008:1 - 5)
		IfNotBlocked
		reached[0][1904] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 659: // STATE 1905 - protocol.pml:169 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1905] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 660: // STATE 1906 - protocol.pml:171 - [((j==x))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1906] = 1;
		if (!((((int)((P0 *)_this)->j)==((int)((P0 *)_this)->x))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 661: // STATE 1907 - protocol.pml:266 - [ex[((me*2)+j)] = 0] (0:2008:13 - 1)
		IfNotBlocked
		reached[0][1907] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+j)] = 0(2008, 1908, 2008) */
		reached[0][1908] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+Agent:j)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+j)] = 0(2008, 1909, 2008) */
		reached[0][1909] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+Agent:j)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+j)] = 0(2008, 1910, 2008) */
		reached[0][1910] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+j)] = 0(2008, 1911, 2008) */
		reached[0][1911] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+Agent:j)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+j)] = 0(2008, 1912, 2008) */
		reached[0][1912] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+j)] = 0(2008, 1913, 2008) */
		reached[0][1913] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = 0(2008, 1914, 2008) */
		reached[0][1914] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = 0(2008, 1915, 2008) */
		reached[0][1915] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(2008, 1916, 2008) */
		reached[0][1916] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+j)] = 0(2008, 1917, 2008) */
		reached[0][1917] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = 0(2008, 1918, 2008) */
		reached[0][1918] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(2008, 2004, 2008) */
		reached[0][2004] = 1;
		;
		/* merge: j = (j+1)(2008, 2005, 2008) */
		reached[0][2005] = 1;
		(trpt+1)->bup.ovals[12] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 14 */
	case 662: // STATE 1921 - protocol.pml:173 - [cand[((me*2)+j)] = (cand[((me*2)+j)]&~((1<<x)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1921] = 1;
		(trpt+1)->bup.oval = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])& ~((1<<((int)((P0 *)_this)->x))));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 663: // STATE 1922 - protocol.pml:175 - [(((dec[((me*2)+j)]&&hw[((me*2)+j)])&&(winner[((me*2)+j)]==x)))] (2001:0:1 - 1)
		IfNotBlocked
		reached[0][1922] = 1;
		if (!(((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: hw[((me*2)+j)] = 0(0, 1923, 2001) */
		reached[0][1923] = 1;
		(trpt+1)->bup.oval = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 1927, 2001) */
		reached[0][1927] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 664: // STATE 1928 - protocol.pml:179 - [((((ex[((me*2)+j)]&&!(dec[((me*2)+j)]))&&anyb[((me*2)+j)])&&(bbid[((me*2)+j)]==x)))] (1997:0:2 - 1)
		IfNotBlocked
		reached[0][1928] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))&&((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->x)))))
			continue;
		/* merge: bfrom[((me*2)+j)] = 0(1997, 1929, 1997) */
		reached[0][1929] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(1997, 1930, 1997) */
		reached[0][1930] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 665: // STATE 1931 - protocol.pml:183 - [((bsent[((me*2)+j)]&&((cand[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1931] = 1;
		if (!((((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 666: // STATE 1932 - protocol.pml:293 - [(broken[me])] (1975:0:4 - 1)
		IfNotBlocked
		reached[0][1932] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(1975, 1933, 1975) */
		reached[0][1933] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1975, 1952, 1975) */
		reached[0][1952] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1975, 1954, 1975) */
		reached[0][1954] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1975, 1955, 1975) */
		reached[0][1955] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1975, 1956, 1975) */
		reached[0][1956] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 667: // STATE 1935 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (1975:0:4 - 1)
		IfNotBlocked
		reached[0][1935] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+j)])) -> (0) : (3) )(1975, 1936, 1975) */
		reached[0][1936] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1975, 1950, 1975) */
		reached[0][1950] = 1;
		;
		/* merge: .(goto)(1975, 1952, 1975) */
		reached[0][1952] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1975, 1954, 1975) */
		reached[0][1954] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1975, 1955, 1975) */
		reached[0][1955] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1975, 1956, 1975) */
		reached[0][1956] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 668: // STATE 1938 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (1975:0:4 - 1)
		IfNotBlocked
		reached[0][1938] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(1975, 1939, 1975) */
		reached[0][1939] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1975, 1948, 1975) */
		reached[0][1948] = 1;
		;
		/* merge: .(goto)(1975, 1950, 1975) */
		reached[0][1950] = 1;
		;
		/* merge: .(goto)(1975, 1952, 1975) */
		reached[0][1952] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1975, 1954, 1975) */
		reached[0][1954] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1975, 1955, 1975) */
		reached[0][1955] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1975, 1956, 1975) */
		reached[0][1956] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 669: // STATE 1940 - protocol.pml:301 - [((hloc[me]!=0))] (1975:0:4 - 1)
		IfNotBlocked
		reached[0][1940] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(1975, 1941, 1975) */
		reached[0][1941] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1975, 1948, 1975) */
		reached[0][1948] = 1;
		;
		/* merge: .(goto)(1975, 1950, 1975) */
		reached[0][1950] = 1;
		;
		/* merge: .(goto)(1975, 1952, 1975) */
		reached[0][1952] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1975, 1954, 1975) */
		reached[0][1954] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1975, 1955, 1975) */
		reached[0][1955] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1975, 1956, 1975) */
		reached[0][1956] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 670: // STATE 1943 - protocol.pml:302 - [cost = 1] (0:1975:4 - 1)
		IfNotBlocked
		reached[0][1943] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1975, 1946, 1975) */
		reached[0][1946] = 1;
		;
		/* merge: .(goto)(1975, 1948, 1975) */
		reached[0][1948] = 1;
		;
		/* merge: .(goto)(1975, 1950, 1975) */
		reached[0][1950] = 1;
		;
		/* merge: .(goto)(1975, 1952, 1975) */
		reached[0][1952] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1975, 1954, 1975) */
		reached[0][1954] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1975, 1955, 1975) */
		reached[0][1955] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1975, 1956, 1975) */
		reached[0][1956] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 671: // STATE 1944 - protocol.pml:302 - [cost = 2] (0:1975:4 - 1)
		IfNotBlocked
		reached[0][1944] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(1975, 1946, 1975) */
		reached[0][1946] = 1;
		;
		/* merge: .(goto)(1975, 1948, 1975) */
		reached[0][1948] = 1;
		;
		/* merge: .(goto)(1975, 1950, 1975) */
		reached[0][1950] = 1;
		;
		/* merge: .(goto)(1975, 1952, 1975) */
		reached[0][1952] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(1975, 1954, 1975) */
		reached[0][1954] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1975, 1955, 1975) */
		reached[0][1955] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1975, 1956, 1975) */
		reached[0][1956] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 672: // STATE 1954 - protocol.pml:311 - [bsent[((me*2)+j)] = 1] (0:1975:3 - 10)
		IfNotBlocked
		reached[0][1954] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(1975, 1955, 1975) */
		reached[0][1955] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(1975, 1956, 1975) */
		reached[0][1956] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 673: // STATE 1957 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1957] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 674: // STATE 1958 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+j)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1958] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 675: // STATE 1959 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (1961:0:0 - 1)
		IfNotBlocked
		reached[0][1959] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 1960, 1961) */
		reached[0][1960] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 676: // STATE 1961 - protocol.pml:122 - [link[((me*6)+i)]!4,j,cost] (1975:0:2 - 1)
		IfNotBlocked
		reached[0][1961] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->j)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, ((int)((P0 *)_this)->j), ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(1975, 1962, 1975) */
		reached[0][1962] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(1975, 1966, 1975) */
		reached[0][1966] = 1;
		;
		/* merge: .(goto)(1975, 1971, 1975) */
		reached[0][1971] = 1;
		;
		/* merge: i = (i+1)(1975, 1972, 1975) */
		reached[0][1972] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 677: // STATE 1964 - protocol.pml:124 - [(1)] (1975:0:1 - 1)
		IfNotBlocked
		reached[0][1964] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1975, 1966, 1975) */
		reached[0][1966] = 1;
		;
		/* merge: .(goto)(1975, 1971, 1975) */
		reached[0][1971] = 1;
		;
		/* merge: i = (i+1)(1975, 1972, 1975) */
		reached[0][1972] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 678: // STATE 1969 - protocol.pml:316 - [(1)] (1975:0:1 - 1)
		IfNotBlocked
		reached[0][1969] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(1975, 1971, 1975) */
		reached[0][1971] = 1;
		;
		/* merge: i = (i+1)(1975, 1972, 1975) */
		reached[0][1972] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 679: // STATE 1972 - protocol.pml:316 - [i = (i+1)] (0:1975:1 - 5)
		IfNotBlocked
		reached[0][1972] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 1976, 1975) */
		reached[0][1976] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 680: // STATE 1978 - protocol.pml:273 - [ex[((me*2)+j)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1978] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 681: // STATE 1979 - protocol.pml:275 - [((dec[((me*2)+j)]||((bfrom[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][1979] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 682: // STATE 1980 - protocol.pml:275 - [(1)] (2008:0:1 - 1)
		IfNotBlocked
		reached[0][1980] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2008, 1992, 2008) */
		reached[0][1992] = 1;
		;
		/* merge: .(goto)(2008, 1998, 2008) */
		reached[0][1998] = 1;
		;
		/* merge: .(goto)(2008, 2002, 2008) */
		reached[0][2002] = 1;
		;
		/* merge: .(goto)(2008, 2004, 2008) */
		reached[0][2004] = 1;
		;
		/* merge: j = (j+1)(2008, 2005, 2008) */
		reached[0][2005] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 683: // STATE 1982 - protocol.pml:277 - [bfrom[((me*2)+j)] = (bfrom[((me*2)+j)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][1982] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 684: // STATE 1983 - protocol.pml:280 - [(((!(anyb[((me*2)+j)])||(cost<bcost[((me*2)+j)]))||((cost==bcost[((me*2)+j)])&&(me<bbid[((me*2)+j)]))))] (2008:0:4 - 1)
		IfNotBlocked
		reached[0][1983] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+j)] = 1(2008, 1984, 2008) */
		reached[0][1984] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = cost(2008, 1985, 2008) */
		reached[0][1985] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = me(2008, 1986, 2008) */
		reached[0][1986] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(2008, 1990, 2008) */
		reached[0][1990] = 1;
		;
		/* merge: .(goto)(2008, 1992, 2008) */
		reached[0][1992] = 1;
		;
		/* merge: .(goto)(2008, 1998, 2008) */
		reached[0][1998] = 1;
		;
		/* merge: .(goto)(2008, 2002, 2008) */
		reached[0][2002] = 1;
		;
		/* merge: .(goto)(2008, 2004, 2008) */
		reached[0][2004] = 1;
		;
		/* merge: j = (j+1)(2008, 2005, 2008) */
		reached[0][2005] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 10 */
	case 685: // STATE 1988 - protocol.pml:284 - [(1)] (2008:0:1 - 1)
		IfNotBlocked
		reached[0][1988] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2008, 1990, 2008) */
		reached[0][1990] = 1;
		;
		/* merge: .(goto)(2008, 1992, 2008) */
		reached[0][1992] = 1;
		;
		/* merge: .(goto)(2008, 1998, 2008) */
		reached[0][1998] = 1;
		;
		/* merge: .(goto)(2008, 2002, 2008) */
		reached[0][2002] = 1;
		;
		/* merge: .(goto)(2008, 2004, 2008) */
		reached[0][2004] = 1;
		;
		/* merge: j = (j+1)(2008, 2005, 2008) */
		reached[0][2005] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 686: // STATE 1996 - protocol.pml:184 - [(1)] (2008:0:1 - 1)
		IfNotBlocked
		reached[0][1996] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2008, 1998, 2008) */
		reached[0][1998] = 1;
		;
		/* merge: .(goto)(2008, 2002, 2008) */
		reached[0][2002] = 1;
		;
		/* merge: .(goto)(2008, 2004, 2008) */
		reached[0][2004] = 1;
		;
		/* merge: j = (j+1)(2008, 2005, 2008) */
		reached[0][2005] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 687: // STATE 2000 - protocol.pml:186 - [(1)] (2008:0:1 - 1)
		IfNotBlocked
		reached[0][2000] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2008, 2002, 2008) */
		reached[0][2002] = 1;
		;
		/* merge: .(goto)(2008, 2004, 2008) */
		reached[0][2004] = 1;
		;
		/* merge: j = (j+1)(2008, 2005, 2008) */
		reached[0][2005] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 688: // STATE 2005 - protocol.pml:189 - [j = (j+1)] (0:2008:1 - 11)
		IfNotBlocked
		reached[0][2005] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2009, 2008) */
		reached[0][2009] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 689: // STATE 2012 - protocol.pml:192 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2012] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2014, 2997) */
		reached[0][2014] = 1;
		;
		/* merge: .(goto)(2997, 2016, 2997) */
		reached[0][2016] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 690: // STATE 2195 - protocol.pml:435 - [.(goto)] (0:2997:0 - 5)
		IfNotBlocked
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 691: // STATE 2018 - protocol.pml:430 - [((k==REQ))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2018] = 1;
		if (!((((P0 *)_this)->k==5)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 692: // STATE 2019 - protocol.pml:325 - [((broken[me]||(((x>>((me/2)-1))&1)==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2019] = 1;
		if (!((((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])||(((((int)((P0 *)_this)->x)>>((((int)((P0 *)_this)->me)/2)-1))&1)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 693: // STATE 2022 - protocol.pml:328 - [((((ex[((me*2)+5)]&&dec[((me*2)+5)])&&hw[((me*2)+5)])&&(y==0)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2022] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]))&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]))&&(((int)((P0 *)_this)->y)==0))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 694: // STATE 2024 - protocol.pml:329 - [((ex[((me*2)+5)]&&dec[((me*2)+5)]))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2024] = 1;
		if (!((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ])&&((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 695: // STATE 2025 - protocol.pml:266 - [ex[((me*2)+5)] = 0] (0:2124:13 - 1)
		IfNotBlocked
		reached[0][2025] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+5)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+5)] = 0(2124, 2026, 2124) */
		reached[0][2026] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+5)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+5)] = 0(2124, 2027, 2124) */
		reached[0][2027] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+5)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+5)] = 0(2124, 2028, 2124) */
		reached[0][2028] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+5)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+5)] = 0(2124, 2029, 2124) */
		reached[0][2029] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+5)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+5)] = 0(2124, 2030, 2124) */
		reached[0][2030] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+5)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+5)] = 0(2124, 2031, 2124) */
		reached[0][2031] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+5)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+5)] = 0(2124, 2032, 2124) */
		reached[0][2032] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+5)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+5)] = 0(2124, 2033, 2124) */
		reached[0][2033] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+5)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+5)] = 0(2124, 2034, 2124) */
		reached[0][2034] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+5)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+5)] = 0(2124, 2035, 2124) */
		reached[0][2035] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+5)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+5)] = 0(2124, 2036, 2124) */
		reached[0][2036] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+5)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: .(goto)(2124, 2041, 2124) */
		reached[0][2041] = 1;
		;
		/* merge: ex[((me*2)+5)] = 1(2124, 2042, 2124) */
		reached[0][2042] = 1;
		(trpt+1)->bup.ovals[12] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+5)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 13 */
	case 696: // STATE 2039 - protocol.pml:330 - [(1)] (2124:0:1 - 1)
		IfNotBlocked
		reached[0][2039] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2124, 2041, 2124) */
		reached[0][2041] = 1;
		;
		/* merge: ex[((me*2)+5)] = 1(2124, 2042, 2124) */
		reached[0][2042] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+5)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 697: // STATE 2042 - protocol.pml:332 - [ex[((me*2)+5)] = 1] (0:2124:1 - 3)
		IfNotBlocked
		reached[0][2042] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+5)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 698: // STATE 2043 - protocol.pml:334 - [(bsent[((me*2)+5)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2043] = 1;
		if (!(((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 699: // STATE 2046 - protocol.pml:336 - [hreq[((me*2)+5)] = 1] (0:2058:2 - 1)
		IfNotBlocked
		reached[0][2046] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+5)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: i = 2(2058, 2047, 2058) */
		reached[0][2047] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2059, 2058) */
		reached[0][2059] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 700: // STATE 2048 - protocol.pml:339 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2048] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 701: // STATE 2049 - protocol.pml:340 - [((((i>=2)&&(((i/2)-1)==((me/2)-1)))&&!(kf[((me*6)+i)])))] (2058:0:2 - 1)
		IfNotBlocked
		reached[0][2049] = 1;
		if (!((((((int)((P0 *)_this)->i)>=2)&&(((((int)((P0 *)_this)->i)/2)-1)==((((int)((P0 *)_this)->me)/2)-1)))&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		/* merge: cand[((me*2)+5)] = (cand[((me*2)+5)]|(1<<i))(2058, 2050, 2058) */
		reached[0][2050] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+5), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ])|(1<<((int)((P0 *)_this)->i)));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+5)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: .(goto)(2058, 2054, 2058) */
		reached[0][2054] = 1;
		;
		/* merge: i = (i+1)(2058, 2055, 2058) */
		reached[0][2055] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2059, 2058) */
		reached[0][2059] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 702: // STATE 2052 - protocol.pml:341 - [(1)] (2058:0:1 - 1)
		IfNotBlocked
		reached[0][2052] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2058, 2054, 2058) */
		reached[0][2054] = 1;
		;
		/* merge: i = (i+1)(2058, 2055, 2058) */
		reached[0][2055] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2059, 2058) */
		reached[0][2059] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 703: // STATE 2055 - protocol.pml:342 - [i = (i+1)] (0:2058:1 - 3)
		IfNotBlocked
		reached[0][2055] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2059, 2058) */
		reached[0][2059] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 704: // STATE 2061 - protocol.pml:293 - [(broken[me])] (2104:0:4 - 1)
		IfNotBlocked
		reached[0][2061] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(2104, 2062, 2104) */
		reached[0][2062] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2104, 2081, 2104) */
		reached[0][2081] = 1;
		;
		/* merge: bsent[((me*2)+5)] = 1(2104, 2083, 2104) */
		reached[0][2083] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+5)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+5)] = (cost==0)(2104, 2084, 2104) */
		reached[0][2084] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+5)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: i = 2(2104, 2085, 2104) */
		reached[0][2085] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 705: // STATE 2064 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (2104:0:4 - 1)
		IfNotBlocked
		reached[0][2064] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+5)])) -> (0) : (3) )(2104, 2065, 2104) */
		reached[0][2065] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2104, 2079, 2104) */
		reached[0][2079] = 1;
		;
		/* merge: .(goto)(2104, 2081, 2104) */
		reached[0][2081] = 1;
		;
		/* merge: bsent[((me*2)+5)] = 1(2104, 2083, 2104) */
		reached[0][2083] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+5)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+5)] = (cost==0)(2104, 2084, 2104) */
		reached[0][2084] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+5)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: i = 2(2104, 2085, 2104) */
		reached[0][2085] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 706: // STATE 2067 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (2104:0:4 - 1)
		IfNotBlocked
		reached[0][2067] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(2104, 2068, 2104) */
		reached[0][2068] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2104, 2077, 2104) */
		reached[0][2077] = 1;
		;
		/* merge: .(goto)(2104, 2079, 2104) */
		reached[0][2079] = 1;
		;
		/* merge: .(goto)(2104, 2081, 2104) */
		reached[0][2081] = 1;
		;
		/* merge: bsent[((me*2)+5)] = 1(2104, 2083, 2104) */
		reached[0][2083] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+5)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+5)] = (cost==0)(2104, 2084, 2104) */
		reached[0][2084] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+5)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: i = 2(2104, 2085, 2104) */
		reached[0][2085] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 707: // STATE 2069 - protocol.pml:301 - [((hloc[me]!=0))] (2104:0:4 - 1)
		IfNotBlocked
		reached[0][2069] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(2104, 2070, 2104) */
		reached[0][2070] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2104, 2077, 2104) */
		reached[0][2077] = 1;
		;
		/* merge: .(goto)(2104, 2079, 2104) */
		reached[0][2079] = 1;
		;
		/* merge: .(goto)(2104, 2081, 2104) */
		reached[0][2081] = 1;
		;
		/* merge: bsent[((me*2)+5)] = 1(2104, 2083, 2104) */
		reached[0][2083] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+5)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+5)] = (cost==0)(2104, 2084, 2104) */
		reached[0][2084] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+5)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: i = 2(2104, 2085, 2104) */
		reached[0][2085] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 708: // STATE 2072 - protocol.pml:302 - [cost = 1] (0:2104:4 - 1)
		IfNotBlocked
		reached[0][2072] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2104, 2075, 2104) */
		reached[0][2075] = 1;
		;
		/* merge: .(goto)(2104, 2077, 2104) */
		reached[0][2077] = 1;
		;
		/* merge: .(goto)(2104, 2079, 2104) */
		reached[0][2079] = 1;
		;
		/* merge: .(goto)(2104, 2081, 2104) */
		reached[0][2081] = 1;
		;
		/* merge: bsent[((me*2)+5)] = 1(2104, 2083, 2104) */
		reached[0][2083] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+5)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+5)] = (cost==0)(2104, 2084, 2104) */
		reached[0][2084] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+5)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: i = 2(2104, 2085, 2104) */
		reached[0][2085] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 709: // STATE 2073 - protocol.pml:302 - [cost = 2] (0:2104:4 - 1)
		IfNotBlocked
		reached[0][2073] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2104, 2075, 2104) */
		reached[0][2075] = 1;
		;
		/* merge: .(goto)(2104, 2077, 2104) */
		reached[0][2077] = 1;
		;
		/* merge: .(goto)(2104, 2079, 2104) */
		reached[0][2079] = 1;
		;
		/* merge: .(goto)(2104, 2081, 2104) */
		reached[0][2081] = 1;
		;
		/* merge: bsent[((me*2)+5)] = 1(2104, 2083, 2104) */
		reached[0][2083] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+5)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+5)] = (cost==0)(2104, 2084, 2104) */
		reached[0][2084] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+5)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: i = 2(2104, 2085, 2104) */
		reached[0][2085] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 710: // STATE 2083 - protocol.pml:311 - [bsent[((me*2)+5)] = 1] (0:2104:3 - 10)
		IfNotBlocked
		reached[0][2083] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+5)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+5)] = (cost==0)(2104, 2084, 2104) */
		reached[0][2084] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+5)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: i = 2(2104, 2085, 2104) */
		reached[0][2085] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 711: // STATE 2086 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2086] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 712: // STATE 2087 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+5)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2087] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 713: // STATE 2088 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2090:0:0 - 1)
		IfNotBlocked
		reached[0][2088] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2089, 2090) */
		reached[0][2089] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 714: // STATE 2090 - protocol.pml:122 - [link[((me*6)+i)]!4,5,cost] (2104:0:2 - 1)
		IfNotBlocked
		reached[0][2090] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, 5, ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(2104, 2091, 2104) */
		reached[0][2091] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2104, 2095, 2104) */
		reached[0][2095] = 1;
		;
		/* merge: .(goto)(2104, 2100, 2104) */
		reached[0][2100] = 1;
		;
		/* merge: i = (i+1)(2104, 2101, 2104) */
		reached[0][2101] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 715: // STATE 2093 - protocol.pml:124 - [(1)] (2104:0:1 - 1)
		IfNotBlocked
		reached[0][2093] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2104, 2095, 2104) */
		reached[0][2095] = 1;
		;
		/* merge: .(goto)(2104, 2100, 2104) */
		reached[0][2100] = 1;
		;
		/* merge: i = (i+1)(2104, 2101, 2104) */
		reached[0][2101] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 716: // STATE 2098 - protocol.pml:316 - [(1)] (2104:0:1 - 1)
		IfNotBlocked
		reached[0][2098] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2104, 2100, 2104) */
		reached[0][2100] = 1;
		;
		/* merge: i = (i+1)(2104, 2101, 2104) */
		reached[0][2101] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 717: // STATE 2101 - protocol.pml:316 - [i = (i+1)] (0:2104:1 - 5)
		IfNotBlocked
		reached[0][2101] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2105, 2104) */
		reached[0][2105] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 718: // STATE 2107 - protocol.pml:273 - [ex[((me*2)+5)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2107] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+5)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 719: // STATE 2108 - protocol.pml:275 - [((dec[((me*2)+5)]||((bfrom[((me*2)+5)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2108] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 720: // STATE 2111 - protocol.pml:277 - [bfrom[((me*2)+5)] = (bfrom[((me*2)+5)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2111] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+5), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+5)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 721: // STATE 2112 - protocol.pml:280 - [(((!(anyb[((me*2)+5)])||(cost<bcost[((me*2)+5)]))||((cost==bcost[((me*2)+5)])&&(me<bbid[((me*2)+5)]))))] (2128:0:3 - 1)
		IfNotBlocked
		reached[0][2112] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+5)] = 1(2128, 2113, 2128) */
		reached[0][2113] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+5), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+5)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+5)] = cost(2128, 2114, 2128) */
		reached[0][2114] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+5), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+5)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+5)] = me(2128, 2115, 2128) */
		reached[0][2115] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+5), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+5)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+5), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 2119, 2128) */
		reached[0][2119] = 1;
		;
		/* merge: .(goto)(0, 2121, 2128) */
		reached[0][2121] = 1;
		;
		/* merge: .(goto)(0, 2125, 2128) */
		reached[0][2125] = 1;
		;
		/* merge: .(goto)(0, 2127, 2128) */
		reached[0][2127] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 722: // STATE 2128 - protocol.pml:348 - [(1)] (2997:0:0 - 11)
		IfNotBlocked
		reached[0][2128] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 723: // STATE 2130 - protocol.pml:431 - [((k==BID))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2130] = 1;
		if (!((((P0 *)_this)->k==4)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 724: // STATE 2131 - protocol.pml:273 - [ex[((me*2)+x)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2131] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:x)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 725: // STATE 2132 - protocol.pml:275 - [((dec[((me*2)+x)]||((bfrom[((me*2)+x)]>>5)&1)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2132] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])>>5)&1))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: x */  (trpt+1)->bup.oval = ((P0 *)_this)->x;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->x = 0;
		_m = 3; goto P999; /* 0 */
	case 726: // STATE 2133 - protocol.pml:275 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2133] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2145, 2997) */
		reached[0][2145] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 727: // STATE 2145 - protocol.pml:287 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][2145] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 728: // STATE 2135 - protocol.pml:277 - [bfrom[((me*2)+x)] = (bfrom[((me*2)+x)]|(1<<5))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2135] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])|(1<<5));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:x)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 729: // STATE 2136 - protocol.pml:280 - [(((!(anyb[((me*2)+x)])||(y<bcost[((me*2)+x)]))||((y==bcost[((me*2)+x)])&&(5<bbid[((me*2)+x)]))))] (2997:0:3 - 1)
		IfNotBlocked
		reached[0][2136] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))||(((int)((P0 *)_this)->y)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))||((((int)((P0 *)_this)->y)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))&&(5<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+x)] = 1(2997, 2137, 2997) */
		reached[0][2137] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:x)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+x)] = y(2997, 2138, 2997) */
		reached[0][2138] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = ((int)((P0 *)_this)->y);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:x)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+x)] = 5(2997, 2139, 2997) */
		reached[0][2139] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 5;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:x)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 2143, 2997) */
		reached[0][2143] = 1;
		;
		/* merge: .(goto)(2997, 2145, 2997) */
		reached[0][2145] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 730: // STATE 2141 - protocol.pml:284 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2141] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2143, 2997) */
		reached[0][2143] = 1;
		;
		/* merge: .(goto)(2997, 2145, 2997) */
		reached[0][2145] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 731: // STATE 2147 - protocol.pml:432 - [((k==REPLY))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2147] = 1;
		if (!((((P0 *)_this)->k==3)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 732: // STATE 2148 - protocol.pml:231 - [(kf[((me*6)+5)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2148] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+5), 36) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 733: // STATE 2149 - protocol.pml:231 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2149] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2177, 2997) */
		reached[0][2177] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 734: // STATE 2177 - protocol.pml:245 - [.(goto)] (0:2997:0 - 10)
		IfNotBlocked
		reached[0][2177] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 735: // STATE 2150 - protocol.pml:232 - [((!(ractive[me])||(((rreplied[me]>>y)&1)&&(rhelper[((me*2)+y)]!=5))))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2150] = 1;
		if (!(( !(((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))||(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ])!=5)))))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 736: // STATE 2151 - protocol.pml:236 - [((ractive[me]&&rinside[me]))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2151] = 1;
		if (!((((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ])&&((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ]))))
			continue;
		/* merge: rextra[me] = (rextra[me]|(1<<5))(2997, 2152, 2997) */
		reached[0][2152] = 1;
		(trpt+1)->bup.oval = ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<5));
#ifdef VAR_RANGES
		logval("rextra[Agent:me]", ((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 2164, 2997) */
		reached[0][2164] = 1;
		;
		/* merge: .(goto)(2997, 2177, 2997) */
		reached[0][2177] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 737: // STATE 2154 - protocol.pml:120 - [(!(kc[((me*6)+5)]))] (2156:0:0 - 1)
		IfNotBlocked
		reached[0][2154] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+5), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+5)]))(0, 2155, 2156) */
		reached[0][2155] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+5), 36) ])), "(!q_full(link[((me*6)+5)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 738: // STATE 2156 - protocol.pml:122 - [link[((me*6)+5)]!2,me,0] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2156] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+5), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+5), 36) ]);
		sprintf(simtmp, "%d", 2); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->me)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+5), 36) ], 0, 2, ((int)((P0 *)_this)->me), 0, 3);
		/* merge: inq[5] = (inq[5]+1)(2997, 2157, 2997) */
		reached[0][2157] = 1;
		(trpt+1)->bup.oval = ((int)now.inq[5]);
		now.inq[5] = (((int)now.inq[5])+1);
#ifdef VAR_RANGES
		logval("inq[5]", ((int)now.inq[5]));
#endif
		;
		/* merge: .(goto)(2997, 2161, 2997) */
		reached[0][2161] = 1;
		;
		/* merge: .(goto)(2997, 2164, 2997) */
		reached[0][2164] = 1;
		;
		/* merge: .(goto)(2997, 2177, 2997) */
		reached[0][2177] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 739: // STATE 2159 - protocol.pml:124 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2159] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2161, 2997) */
		reached[0][2161] = 1;
		;
		/* merge: .(goto)(2997, 2164, 2997) */
		reached[0][2164] = 1;
		;
		/* merge: .(goto)(2997, 2177, 2997) */
		reached[0][2177] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 740: // STATE 2165 - protocol.pml:239 - [(((rreplied[me]>>y)&1))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2165] = 1;
		if (!(((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->y))&1)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: y */  (trpt+1)->bup.oval = ((P0 *)_this)->y;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->y = 0;
		_m = 3; goto P999; /* 0 */
	case 741: // STATE 2166 - protocol.pml:239 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2166] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2177, 2997) */
		reached[0][2177] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 742: // STATE 2168 - protocol.pml:241 - [rreplied[me] = (rreplied[me]|(1<<y))] (0:2174:2 - 1)
		IfNotBlocked
		reached[0][2168] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])|(1<<((int)((P0 *)_this)->y)));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: rhelper[((me*2)+y)] = 5(2174, 2169, 2174) */
		reached[0][2169] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]);
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = 5;
#ifdef VAR_RANGES
		logval("rhelper[((Agent:me*2)+Agent:y)]", ((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->y)), 4) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 743: // STATE 2170 - protocol.pml:243 - [((rreplied[me]==3))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2170] = 1;
		if (!((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])==3)))
			continue;
		/* merge: answered[me] = 1(2997, 2171, 2997) */
		reached[0][2171] = 1;
		(trpt+1)->bup.oval = ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.answered[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("answered[Agent:me]", ((int)now.answered[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2997, 2175, 2997) */
		reached[0][2175] = 1;
		;
		/* merge: .(goto)(2997, 2177, 2997) */
		reached[0][2177] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 744: // STATE 2173 - protocol.pml:243 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2173] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2175, 2997) */
		reached[0][2175] = 1;
		;
		/* merge: .(goto)(2997, 2177, 2997) */
		reached[0][2177] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 745: // STATE 2179 - protocol.pml:433 - [((k==CONFIRM))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2179] = 1;
		if (!((((P0 *)_this)->k==2)))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: k */  (trpt+1)->bup.oval = ((P0 *)_this)->k;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->k = 0;
		_m = 3; goto P999; /* 0 */
	case 746: // STATE 2180 - protocol.pml:418 - [(served[((me*2)+x)])] (2187:0:2 - 1)
		IfNotBlocked
		reached[0][2180] = 1;
		if (!(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ])))
			continue;
		/* merge: served[((me*2)+x)] = 0(2187, 2181, 2187) */
		reached[0][2181] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:x)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+x)] = 0(2187, 2182, 2187) */
		reached[0][2182] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:x)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->x)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 747: // STATE 2183 - protocol.pml:421 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2183] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(2997, 2184, 2997) */
		reached[0][2184] = 1;
		(trpt+1)->bup.oval = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2997, 2188, 2997) */
		reached[0][2188] = 1;
		;
		/* merge: .(goto)(2997, 2192, 2997) */
		reached[0][2192] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 748: // STATE 2186 - protocol.pml:421 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2186] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2188, 2997) */
		reached[0][2188] = 1;
		;
		/* merge: .(goto)(2997, 2192, 2997) */
		reached[0][2192] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 749: // STATE 2192 - protocol.pml:424 - [.(goto)] (0:2997:0 - 4)
		IfNotBlocked
		reached[0][2192] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 750: // STATE 2190 - protocol.pml:422 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2190] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2192, 2997) */
		reached[0][2192] = 1;
		;
		/* merge: .(goto)(2997, 2195, 2997) */
		reached[0][2195] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 751: // STATE 2198 - protocol.pml:483 - [((crashed[(me^1)]&&!(kf[((me*6)+(me^1))])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2198] = 1;
		if (!((((int)now.crashed[ Index((((int)((P0 *)_this)->me)^1), 6) ])&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+(((int)((P0 *)_this)->me)^1)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 752: // STATE 2199 - protocol.pml:198 - [warned[(me^1)] = 1] (0:2219:2 - 1)
		IfNotBlocked
		reached[0][2199] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.warned[ Index((((int)((P0 *)_this)->me)^1), 6) ]);
		now.warned[ Index((((P0 *)_this)->me^1), 6) ] = 1;
#ifdef VAR_RANGES
		logval("warned[(Agent:me^1)]", ((int)now.warned[ Index((((int)((P0 *)_this)->me)^1), 6) ]));
#endif
		;
		/* merge: i = 0(2219, 2200, 2219) */
		reached[0][2200] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 0;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2220, 2219) */
		reached[0][2220] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 753: // STATE 2201 - protocol.pml:201 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2201] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 754: // STATE 2202 - protocol.pml:201 - [((i!=me))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2202] = 1;
		if (!((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 755: // STATE 2203 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2205:0:0 - 1)
		IfNotBlocked
		reached[0][2203] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2204, 2205) */
		reached[0][2204] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 756: // STATE 2205 - protocol.pml:122 - [link[((me*6)+i)]!1,(me^1),6] (2219:0:2 - 1)
		IfNotBlocked
		reached[0][2205] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 1); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", (((int)((P0 *)_this)->me)^1)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 6); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 1, (((int)((P0 *)_this)->me)^1), 6, 3);
		/* merge: inq[i] = (inq[i]+1)(2219, 2206, 2219) */
		reached[0][2206] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2219, 2210, 2219) */
		reached[0][2210] = 1;
		;
		/* merge: .(goto)(2219, 2215, 2219) */
		reached[0][2215] = 1;
		;
		/* merge: i = (i+1)(2219, 2216, 2219) */
		reached[0][2216] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2220, 2219) */
		reached[0][2220] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 757: // STATE 2208 - protocol.pml:124 - [(1)] (2219:0:1 - 1)
		IfNotBlocked
		reached[0][2208] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2219, 2210, 2219) */
		reached[0][2210] = 1;
		;
		/* merge: .(goto)(2219, 2215, 2219) */
		reached[0][2215] = 1;
		;
		/* merge: i = (i+1)(2219, 2216, 2219) */
		reached[0][2216] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2220, 2219) */
		reached[0][2220] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 758: // STATE 2213 - protocol.pml:201 - [(1)] (2219:0:1 - 1)
		IfNotBlocked
		reached[0][2213] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2219, 2215, 2219) */
		reached[0][2215] = 1;
		;
		/* merge: i = (i+1)(2219, 2216, 2219) */
		reached[0][2216] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2220, 2219) */
		reached[0][2220] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 759: // STATE 2216 - protocol.pml:201 - [i = (i+1)] (0:2219:1 - 5)
		IfNotBlocked
		reached[0][2216] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2220, 2219) */
		reached[0][2220] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 760: // STATE 2222 - protocol.pml:131 - [(kf[((me*6)+(me^1))])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2222] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+(((int)((P0 *)_this)->me)^1)), 36) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 761: // STATE 2223 - protocol.pml:131 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2223] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2403, 2997) */
		reached[0][2403] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 762: // STATE 2403 - protocol.pml:195 - [.(goto)] (0:2997:0 - 2)
		IfNotBlocked
		reached[0][2403] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 763: // STATE 2225 - protocol.pml:133 - [kf[((me*6)+(me^1))] = 1] (0:2400:2 - 1)
		IfNotBlocked
		reached[0][2225] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+(((int)((P0 *)_this)->me)^1)), 36) ]);
		now.kf[ Index(((((P0 *)_this)->me*6)+(((P0 *)_this)->me^1)), 36) ] = 1;
#ifdef VAR_RANGES
		logval("kf[((Agent:me*6)+(Agent:me^1))]", ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+(((int)((P0 *)_this)->me)^1)), 36) ]));
#endif
		;
		/* merge: kc[((me*6)+(me^1))] = (6==M_CRASH)(2400, 2226, 2400) */
		reached[0][2226] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+(((int)((P0 *)_this)->me)^1)), 36) ]);
		now.kc[ Index(((((P0 *)_this)->me*6)+(((P0 *)_this)->me^1)), 36) ] = (6==6);
#ifdef VAR_RANGES
		logval("kc[((Agent:me*6)+(Agent:me^1))]", ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+(((int)((P0 *)_this)->me)^1)), 36) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 764: // STATE 2227 - protocol.pml:136 - [((((me<2)&&ractive[me])&&!(rinside[me])))] (2239:0:1 - 1)
		IfNotBlocked
		reached[0][2227] = 1;
		if (!((((((int)((P0 *)_this)->me)<2)&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&& !(((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ])))))
			continue;
		/* merge: j = 0(0, 2228, 2239) */
		reached[0][2228] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2240, 2239) */
		reached[0][2240] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 765: // STATE 2229 - protocol.pml:140 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2229] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 766: // STATE 2230 - protocol.pml:142 - [((((rreplied[me]>>j)&1)&&(rhelper[((me*2)+j)]==(me^1))))] (2239:0:2 - 1)
		IfNotBlocked
		reached[0][2230] = 1;
		if (!((((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->j))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 4) ])==(((int)((P0 *)_this)->me)^1)))))
			continue;
		/* merge: rreplied[me] = (rreplied[me]&~((1<<j)))(2239, 2231, 2239) */
		reached[0][2231] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])& ~((1<<((int)((P0 *)_this)->j))));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2239, 2235, 2239) */
		reached[0][2235] = 1;
		;
		/* merge: j = (j+1)(2239, 2236, 2239) */
		reached[0][2236] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2240, 2239) */
		reached[0][2240] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 767: // STATE 2233 - protocol.pml:144 - [(1)] (2239:0:1 - 1)
		IfNotBlocked
		reached[0][2233] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2239, 2235, 2239) */
		reached[0][2235] = 1;
		;
		/* merge: j = (j+1)(2239, 2236, 2239) */
		reached[0][2236] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2240, 2239) */
		reached[0][2240] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 768: // STATE 2236 - protocol.pml:146 - [j = (j+1)] (0:2239:1 - 3)
		IfNotBlocked
		reached[0][2236] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2240, 2239) */
		reached[0][2240] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 769: // STATE 2242 - protocol.pml:150 - [((((me^1)>=2)&&(((3&~(rreplied[me]))>>(((me^1)/2)-1))&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2242] = 1;
		if (!((((((int)((P0 *)_this)->me)^1)>=2)&&(((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))>>(((((int)((P0 *)_this)->me)^1)/2)-1))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 770: // STATE 2243 - protocol.pml:211 - [chi = ( (1) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2243] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (1) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 771: // STATE 2244 - protocol.pml:213 - [(1)] (2269:0:2 - 1)
		IfNotBlocked
		reached[0][2244] = 1;
		if (!(1))
			continue;
		/* merge: rresends[me] = 1(2269, 2245, 2269) */
		reached[0][2245] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2269, 2249, 2269) */
		reached[0][2249] = 1;
		;
		/* merge: i = 2(2269, 2250, 2269) */
		reached[0][2250] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2270, 2269) */
		reached[0][2270] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 772: // STATE 2247 - protocol.pml:214 - [requested[me] = 1] (0:2269:2 - 1)
		IfNotBlocked
		reached[0][2247] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2269, 2249, 2269) */
		reached[0][2249] = 1;
		;
		/* merge: i = 2(2269, 2250, 2269) */
		reached[0][2250] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2270, 2269) */
		reached[0][2270] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 773: // STATE 2250 - protocol.pml:216 - [i = 2] (0:2269:1 - 3)
		IfNotBlocked
		reached[0][2250] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2270, 2269) */
		reached[0][2270] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 774: // STATE 2251 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2251] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 775: // STATE 2252 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2252] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 776: // STATE 2253 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2255:0:0 - 1)
		IfNotBlocked
		reached[0][2253] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2254, 2255) */
		reached[0][2254] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 777: // STATE 2255 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (2269:0:2 - 1)
		IfNotBlocked
		reached[0][2255] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(2269, 2256, 2269) */
		reached[0][2256] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2269, 2260, 2269) */
		reached[0][2260] = 1;
		;
		/* merge: .(goto)(2269, 2265, 2269) */
		reached[0][2265] = 1;
		;
		/* merge: i = (i+1)(2269, 2266, 2269) */
		reached[0][2266] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2270, 2269) */
		reached[0][2270] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 778: // STATE 2258 - protocol.pml:124 - [(1)] (2269:0:1 - 1)
		IfNotBlocked
		reached[0][2258] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2269, 2260, 2269) */
		reached[0][2260] = 1;
		;
		/* merge: .(goto)(2269, 2265, 2269) */
		reached[0][2265] = 1;
		;
		/* merge: i = (i+1)(2269, 2266, 2269) */
		reached[0][2266] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2270, 2269) */
		reached[0][2270] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 779: // STATE 2263 - protocol.pml:221 - [(1)] (2269:0:1 - 1)
		IfNotBlocked
		reached[0][2263] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2269, 2265, 2269) */
		reached[0][2265] = 1;
		;
		/* merge: i = (i+1)(2269, 2266, 2269) */
		reached[0][2266] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2270, 2269) */
		reached[0][2270] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 780: // STATE 2266 - protocol.pml:223 - [i = (i+1)] (0:2269:1 - 5)
		IfNotBlocked
		reached[0][2266] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2270, 2269) */
		reached[0][2270] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 781: // STATE 2274 - protocol.pml:151 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2274] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2276, 2997) */
		reached[0][2276] = 1;
		;
		/* merge: .(goto)(2997, 2401, 2997) */
		reached[0][2401] = 1;
		;
		/* merge: .(goto)(2997, 2403, 2997) */
		reached[0][2403] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 782: // STATE 2401 - protocol.pml:194 - [.(goto)] (0:2997:0 - 9)
		IfNotBlocked
		reached[0][2401] = 1;
		;
		/* merge: .(goto)(2997, 2403, 2997) */
		reached[0][2403] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 783: // STATE 2277 - protocol.pml:153 - [((me>=2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2277] = 1;
		if (!((((int)((P0 *)_this)->me)>=2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 784: // STATE 2278 - protocol.pml:156 - [((((me^1)<2)&&served[((me*2)+(me^1))]))] (2285:0:2 - 1)
		IfNotBlocked
		reached[0][2278] = 1;
		if (!((((((int)((P0 *)_this)->me)^1)<2)&&((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+(((int)((P0 *)_this)->me)^1)), 12) ]))))
			continue;
		/* merge: served[((me*2)+(me^1))] = 0(2285, 2279, 2285) */
		reached[0][2279] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+(((int)((P0 *)_this)->me)^1)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+(((P0 *)_this)->me^1)), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+(Agent:me^1))]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+(((int)((P0 *)_this)->me)^1)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+(me^1))] = 0(2285, 2280, 2285) */
		reached[0][2280] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+(((int)((P0 *)_this)->me)^1)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+(((P0 *)_this)->me^1)), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+(Agent:me^1))]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+(((int)((P0 *)_this)->me)^1)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 785: // STATE 2281 - protocol.pml:160 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (2395:0:2 - 1)
		IfNotBlocked
		reached[0][2281] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(2395, 2282, 2395) */
		reached[0][2282] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2395, 2286, 2395) */
		reached[0][2286] = 1;
		;
		/* merge: .(goto)(2395, 2290, 2395) */
		reached[0][2290] = 1;
		;
		/* merge: j = 0(2395, 2291, 2395) */
		reached[0][2291] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 786: // STATE 2284 - protocol.pml:161 - [(1)] (2395:0:1 - 1)
		IfNotBlocked
		reached[0][2284] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2395, 2286, 2395) */
		reached[0][2286] = 1;
		;
		/* merge: .(goto)(2395, 2290, 2395) */
		reached[0][2290] = 1;
		;
		/* merge: j = 0(2395, 2291, 2395) */
		reached[0][2291] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 787: // STATE 2288 - protocol.pml:163 - [(1)] (2395:0:1 - 1)
		IfNotBlocked
		reached[0][2288] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2395, 2290, 2395) */
		reached[0][2290] = 1;
		;
		/* merge: j = 0(2395, 2291, 2395) */
		reached[0][2291] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 788: // STATE 2291 - protocol.pml:167 - [j = 0] (0:2395:1 - 5)
		IfNotBlocked
		reached[0][2291] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 789: // STATE 2292 - protocol.pml:169 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2292] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 790: // STATE 2293 - protocol.pml:171 - [((j==(me^1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2293] = 1;
		if (!((((int)((P0 *)_this)->j)==(((int)((P0 *)_this)->me)^1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 791: // STATE 2294 - protocol.pml:266 - [ex[((me*2)+j)] = 0] (0:2395:13 - 1)
		IfNotBlocked
		reached[0][2294] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+j)] = 0(2395, 2295, 2395) */
		reached[0][2295] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+Agent:j)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+j)] = 0(2395, 2296, 2395) */
		reached[0][2296] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+Agent:j)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+j)] = 0(2395, 2297, 2395) */
		reached[0][2297] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+j)] = 0(2395, 2298, 2395) */
		reached[0][2298] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+Agent:j)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+j)] = 0(2395, 2299, 2395) */
		reached[0][2299] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+j)] = 0(2395, 2300, 2395) */
		reached[0][2300] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = 0(2395, 2301, 2395) */
		reached[0][2301] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = 0(2395, 2302, 2395) */
		reached[0][2302] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(2395, 2303, 2395) */
		reached[0][2303] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+j)] = 0(2395, 2304, 2395) */
		reached[0][2304] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = 0(2395, 2305, 2395) */
		reached[0][2305] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(2395, 2391, 2395) */
		reached[0][2391] = 1;
		;
		/* merge: j = (j+1)(2395, 2392, 2395) */
		reached[0][2392] = 1;
		(trpt+1)->bup.ovals[12] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 14 */
	case 792: // STATE 2308 - protocol.pml:173 - [cand[((me*2)+j)] = (cand[((me*2)+j)]&~((1<<(me^1))))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2308] = 1;
		(trpt+1)->bup.oval = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])& ~((1<<(((int)((P0 *)_this)->me)^1))));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 793: // STATE 2309 - protocol.pml:175 - [(((dec[((me*2)+j)]&&hw[((me*2)+j)])&&(winner[((me*2)+j)]==(me^1))))] (2388:0:1 - 1)
		IfNotBlocked
		reached[0][2309] = 1;
		if (!(((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==(((int)((P0 *)_this)->me)^1)))))
			continue;
		/* merge: hw[((me*2)+j)] = 0(0, 2310, 2388) */
		reached[0][2310] = 1;
		(trpt+1)->bup.oval = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 2314, 2388) */
		reached[0][2314] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 794: // STATE 2315 - protocol.pml:179 - [((((ex[((me*2)+j)]&&!(dec[((me*2)+j)]))&&anyb[((me*2)+j)])&&(bbid[((me*2)+j)]==(me^1))))] (2384:0:2 - 1)
		IfNotBlocked
		reached[0][2315] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))&&((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==(((int)((P0 *)_this)->me)^1)))))
			continue;
		/* merge: bfrom[((me*2)+j)] = 0(2384, 2316, 2384) */
		reached[0][2316] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(2384, 2317, 2384) */
		reached[0][2317] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 795: // STATE 2318 - protocol.pml:183 - [((bsent[((me*2)+j)]&&((cand[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2318] = 1;
		if (!((((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 796: // STATE 2319 - protocol.pml:293 - [(broken[me])] (2362:0:4 - 1)
		IfNotBlocked
		reached[0][2319] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(2362, 2320, 2362) */
		reached[0][2320] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2362, 2339, 2362) */
		reached[0][2339] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2362, 2341, 2362) */
		reached[0][2341] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2362, 2342, 2362) */
		reached[0][2342] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2362, 2343, 2362) */
		reached[0][2343] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 797: // STATE 2322 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (2362:0:4 - 1)
		IfNotBlocked
		reached[0][2322] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+j)])) -> (0) : (3) )(2362, 2323, 2362) */
		reached[0][2323] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2362, 2337, 2362) */
		reached[0][2337] = 1;
		;
		/* merge: .(goto)(2362, 2339, 2362) */
		reached[0][2339] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2362, 2341, 2362) */
		reached[0][2341] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2362, 2342, 2362) */
		reached[0][2342] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2362, 2343, 2362) */
		reached[0][2343] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 798: // STATE 2325 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (2362:0:4 - 1)
		IfNotBlocked
		reached[0][2325] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(2362, 2326, 2362) */
		reached[0][2326] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2362, 2335, 2362) */
		reached[0][2335] = 1;
		;
		/* merge: .(goto)(2362, 2337, 2362) */
		reached[0][2337] = 1;
		;
		/* merge: .(goto)(2362, 2339, 2362) */
		reached[0][2339] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2362, 2341, 2362) */
		reached[0][2341] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2362, 2342, 2362) */
		reached[0][2342] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2362, 2343, 2362) */
		reached[0][2343] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 799: // STATE 2327 - protocol.pml:301 - [((hloc[me]!=0))] (2362:0:4 - 1)
		IfNotBlocked
		reached[0][2327] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(2362, 2328, 2362) */
		reached[0][2328] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2362, 2335, 2362) */
		reached[0][2335] = 1;
		;
		/* merge: .(goto)(2362, 2337, 2362) */
		reached[0][2337] = 1;
		;
		/* merge: .(goto)(2362, 2339, 2362) */
		reached[0][2339] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2362, 2341, 2362) */
		reached[0][2341] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2362, 2342, 2362) */
		reached[0][2342] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2362, 2343, 2362) */
		reached[0][2343] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 800: // STATE 2330 - protocol.pml:302 - [cost = 1] (0:2362:4 - 1)
		IfNotBlocked
		reached[0][2330] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2362, 2333, 2362) */
		reached[0][2333] = 1;
		;
		/* merge: .(goto)(2362, 2335, 2362) */
		reached[0][2335] = 1;
		;
		/* merge: .(goto)(2362, 2337, 2362) */
		reached[0][2337] = 1;
		;
		/* merge: .(goto)(2362, 2339, 2362) */
		reached[0][2339] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2362, 2341, 2362) */
		reached[0][2341] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2362, 2342, 2362) */
		reached[0][2342] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2362, 2343, 2362) */
		reached[0][2343] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 801: // STATE 2331 - protocol.pml:302 - [cost = 2] (0:2362:4 - 1)
		IfNotBlocked
		reached[0][2331] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2362, 2333, 2362) */
		reached[0][2333] = 1;
		;
		/* merge: .(goto)(2362, 2335, 2362) */
		reached[0][2335] = 1;
		;
		/* merge: .(goto)(2362, 2337, 2362) */
		reached[0][2337] = 1;
		;
		/* merge: .(goto)(2362, 2339, 2362) */
		reached[0][2339] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2362, 2341, 2362) */
		reached[0][2341] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2362, 2342, 2362) */
		reached[0][2342] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2362, 2343, 2362) */
		reached[0][2343] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 802: // STATE 2341 - protocol.pml:311 - [bsent[((me*2)+j)] = 1] (0:2362:3 - 10)
		IfNotBlocked
		reached[0][2341] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2362, 2342, 2362) */
		reached[0][2342] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2362, 2343, 2362) */
		reached[0][2343] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 803: // STATE 2344 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2344] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 804: // STATE 2345 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+j)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2345] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 805: // STATE 2346 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2348:0:0 - 1)
		IfNotBlocked
		reached[0][2346] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2347, 2348) */
		reached[0][2347] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 806: // STATE 2348 - protocol.pml:122 - [link[((me*6)+i)]!4,j,cost] (2362:0:2 - 1)
		IfNotBlocked
		reached[0][2348] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->j)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, ((int)((P0 *)_this)->j), ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(2362, 2349, 2362) */
		reached[0][2349] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2362, 2353, 2362) */
		reached[0][2353] = 1;
		;
		/* merge: .(goto)(2362, 2358, 2362) */
		reached[0][2358] = 1;
		;
		/* merge: i = (i+1)(2362, 2359, 2362) */
		reached[0][2359] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 807: // STATE 2351 - protocol.pml:124 - [(1)] (2362:0:1 - 1)
		IfNotBlocked
		reached[0][2351] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2362, 2353, 2362) */
		reached[0][2353] = 1;
		;
		/* merge: .(goto)(2362, 2358, 2362) */
		reached[0][2358] = 1;
		;
		/* merge: i = (i+1)(2362, 2359, 2362) */
		reached[0][2359] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 808: // STATE 2356 - protocol.pml:316 - [(1)] (2362:0:1 - 1)
		IfNotBlocked
		reached[0][2356] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2362, 2358, 2362) */
		reached[0][2358] = 1;
		;
		/* merge: i = (i+1)(2362, 2359, 2362) */
		reached[0][2359] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 809: // STATE 2359 - protocol.pml:316 - [i = (i+1)] (0:2362:1 - 5)
		IfNotBlocked
		reached[0][2359] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2363, 2362) */
		reached[0][2363] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 810: // STATE 2365 - protocol.pml:273 - [ex[((me*2)+j)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2365] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 811: // STATE 2366 - protocol.pml:275 - [((dec[((me*2)+j)]||((bfrom[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2366] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 812: // STATE 2367 - protocol.pml:275 - [(1)] (2395:0:1 - 1)
		IfNotBlocked
		reached[0][2367] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2395, 2379, 2395) */
		reached[0][2379] = 1;
		;
		/* merge: .(goto)(2395, 2385, 2395) */
		reached[0][2385] = 1;
		;
		/* merge: .(goto)(2395, 2389, 2395) */
		reached[0][2389] = 1;
		;
		/* merge: .(goto)(2395, 2391, 2395) */
		reached[0][2391] = 1;
		;
		/* merge: j = (j+1)(2395, 2392, 2395) */
		reached[0][2392] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 813: // STATE 2369 - protocol.pml:277 - [bfrom[((me*2)+j)] = (bfrom[((me*2)+j)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2369] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 814: // STATE 2370 - protocol.pml:280 - [(((!(anyb[((me*2)+j)])||(cost<bcost[((me*2)+j)]))||((cost==bcost[((me*2)+j)])&&(me<bbid[((me*2)+j)]))))] (2395:0:4 - 1)
		IfNotBlocked
		reached[0][2370] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+j)] = 1(2395, 2371, 2395) */
		reached[0][2371] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = cost(2395, 2372, 2395) */
		reached[0][2372] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = me(2395, 2373, 2395) */
		reached[0][2373] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(2395, 2377, 2395) */
		reached[0][2377] = 1;
		;
		/* merge: .(goto)(2395, 2379, 2395) */
		reached[0][2379] = 1;
		;
		/* merge: .(goto)(2395, 2385, 2395) */
		reached[0][2385] = 1;
		;
		/* merge: .(goto)(2395, 2389, 2395) */
		reached[0][2389] = 1;
		;
		/* merge: .(goto)(2395, 2391, 2395) */
		reached[0][2391] = 1;
		;
		/* merge: j = (j+1)(2395, 2392, 2395) */
		reached[0][2392] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 10 */
	case 815: // STATE 2375 - protocol.pml:284 - [(1)] (2395:0:1 - 1)
		IfNotBlocked
		reached[0][2375] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2395, 2377, 2395) */
		reached[0][2377] = 1;
		;
		/* merge: .(goto)(2395, 2379, 2395) */
		reached[0][2379] = 1;
		;
		/* merge: .(goto)(2395, 2385, 2395) */
		reached[0][2385] = 1;
		;
		/* merge: .(goto)(2395, 2389, 2395) */
		reached[0][2389] = 1;
		;
		/* merge: .(goto)(2395, 2391, 2395) */
		reached[0][2391] = 1;
		;
		/* merge: j = (j+1)(2395, 2392, 2395) */
		reached[0][2392] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 816: // STATE 2383 - protocol.pml:184 - [(1)] (2395:0:1 - 1)
		IfNotBlocked
		reached[0][2383] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2395, 2385, 2395) */
		reached[0][2385] = 1;
		;
		/* merge: .(goto)(2395, 2389, 2395) */
		reached[0][2389] = 1;
		;
		/* merge: .(goto)(2395, 2391, 2395) */
		reached[0][2391] = 1;
		;
		/* merge: j = (j+1)(2395, 2392, 2395) */
		reached[0][2392] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 817: // STATE 2387 - protocol.pml:186 - [(1)] (2395:0:1 - 1)
		IfNotBlocked
		reached[0][2387] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2395, 2389, 2395) */
		reached[0][2389] = 1;
		;
		/* merge: .(goto)(2395, 2391, 2395) */
		reached[0][2391] = 1;
		;
		/* merge: j = (j+1)(2395, 2392, 2395) */
		reached[0][2392] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 818: // STATE 2392 - protocol.pml:189 - [j = (j+1)] (0:2395:1 - 11)
		IfNotBlocked
		reached[0][2392] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2396, 2395) */
		reached[0][2396] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 819: // STATE 2399 - protocol.pml:192 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2399] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2401, 2997) */
		reached[0][2401] = 1;
		;
		/* merge: .(goto)(2997, 2403, 2997) */
		reached[0][2403] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 820: // STATE 2407 - protocol.pml:485 - [(((nfail<1)&&!(failed_ever[me])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2407] = 1;
		if (!(((((int)now.nfail)<1)&& !(((int)now.failed_ever[ Index(((int)((P0 *)_this)->me), 6) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 821: // STATE 2408 - protocol.pml:440 - [nfail = (nfail+1)] (0:2627:2 - 1)
		IfNotBlocked
		reached[0][2408] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.nfail);
		now.nfail = (((int)now.nfail)+1);
#ifdef VAR_RANGES
		logval("nfail", ((int)now.nfail));
#endif
		;
		/* merge: failed_ever[me] = 1(2627, 2409, 2627) */
		reached[0][2409] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.failed_ever[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.failed_ever[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("failed_ever[Agent:me]", ((int)now.failed_ever[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 822: // STATE 2410 - protocol.pml:443 - [broken[me] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2410] = 1;
		(trpt+1)->bup.oval = ((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.broken[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("broken[Agent:me]", ((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 823: // STATE 2411 - protocol.pml:445 - [((me<2))] (2625:0:1 - 1)
		IfNotBlocked
		reached[0][2411] = 1;
		if (!((((int)((P0 *)_this)->me)<2)))
			continue;
		/* merge: ractive[me] = 0(0, 2412, 2625) */
		reached[0][2412] = 1;
		(trpt+1)->bup.oval = ((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.ractive[ Index(((P0 *)_this)->me, 2) ] = 0;
#ifdef VAR_RANGES
		logval("ractive[Agent:me]", ((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(0, 2418, 2625) */
		reached[0][2418] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 824: // STATE 2414 - protocol.pml:446 - [served[((me*2)+0)] = 0] (0:2625:3 - 1)
		IfNotBlocked
		reached[0][2414] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+0)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: served[((me*2)+1)] = 0(2625, 2415, 2625) */
		reached[0][2415] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+1)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: atprov[me] = 0(2625, 2416, 2625) */
		reached[0][2416] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(0, 2418, 2625) */
		reached[0][2418] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 825: // STATE 2419 - protocol.pml:198 - [warned[me] = 1] (0:2439:2 - 1)
		IfNotBlocked
		reached[0][2419] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.warned[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.warned[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("warned[Agent:me]", ((int)now.warned[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: i = 0(2439, 2420, 2439) */
		reached[0][2420] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 0;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2440, 2439) */
		reached[0][2440] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 826: // STATE 2421 - protocol.pml:201 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2421] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 827: // STATE 2422 - protocol.pml:201 - [((i!=me))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2422] = 1;
		if (!((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 828: // STATE 2423 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2425:0:0 - 1)
		IfNotBlocked
		reached[0][2423] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2424, 2425) */
		reached[0][2424] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 829: // STATE 2425 - protocol.pml:122 - [link[((me*6)+i)]!1,me,7] (2439:0:2 - 1)
		IfNotBlocked
		reached[0][2425] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 1); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->me)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 7); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 1, ((int)((P0 *)_this)->me), 7, 3);
		/* merge: inq[i] = (inq[i]+1)(2439, 2426, 2439) */
		reached[0][2426] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2439, 2430, 2439) */
		reached[0][2430] = 1;
		;
		/* merge: .(goto)(2439, 2435, 2439) */
		reached[0][2435] = 1;
		;
		/* merge: i = (i+1)(2439, 2436, 2439) */
		reached[0][2436] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2440, 2439) */
		reached[0][2440] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 830: // STATE 2428 - protocol.pml:124 - [(1)] (2439:0:1 - 1)
		IfNotBlocked
		reached[0][2428] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2439, 2430, 2439) */
		reached[0][2430] = 1;
		;
		/* merge: .(goto)(2439, 2435, 2439) */
		reached[0][2435] = 1;
		;
		/* merge: i = (i+1)(2439, 2436, 2439) */
		reached[0][2436] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2440, 2439) */
		reached[0][2440] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 831: // STATE 2433 - protocol.pml:201 - [(1)] (2439:0:1 - 1)
		IfNotBlocked
		reached[0][2433] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2439, 2435, 2439) */
		reached[0][2435] = 1;
		;
		/* merge: i = (i+1)(2439, 2436, 2439) */
		reached[0][2436] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2440, 2439) */
		reached[0][2440] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 832: // STATE 2436 - protocol.pml:201 - [i = (i+1)] (0:2439:1 - 5)
		IfNotBlocked
		reached[0][2436] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2440, 2439) */
		reached[0][2440] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 833: // STATE 2442 - protocol.pml:131 - [(kf[((me*6)+me)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2442] = 1;
		if (!(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->me)), 36) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 834: // STATE 2445 - protocol.pml:133 - [kf[((me*6)+me)] = 1] (0:2620:2 - 1)
		IfNotBlocked
		reached[0][2445] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->me)), 36) ]);
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->me), 36) ] = 1;
#ifdef VAR_RANGES
		logval("kf[((Agent:me*6)+Agent:me)]", ((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->me)), 36) ]));
#endif
		;
		/* merge: kc[((me*6)+me)] = (7==M_CRASH)(2620, 2446, 2620) */
		reached[0][2446] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->me)), 36) ]);
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->me), 36) ] = (7==6);
#ifdef VAR_RANGES
		logval("kc[((Agent:me*6)+Agent:me)]", ((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->me)), 36) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 835: // STATE 2447 - protocol.pml:136 - [((((me<2)&&ractive[me])&&!(rinside[me])))] (2459:0:1 - 1)
		IfNotBlocked
		reached[0][2447] = 1;
		if (!((((((int)((P0 *)_this)->me)<2)&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&& !(((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ])))))
			continue;
		/* merge: j = 0(0, 2448, 2459) */
		reached[0][2448] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2460, 2459) */
		reached[0][2460] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 836: // STATE 2449 - protocol.pml:140 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2449] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 837: // STATE 2450 - protocol.pml:142 - [((((rreplied[me]>>j)&1)&&(rhelper[((me*2)+j)]==me)))] (2459:0:2 - 1)
		IfNotBlocked
		reached[0][2450] = 1;
		if (!((((((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->j))&1)&&(((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 4) ])==((int)((P0 *)_this)->me)))))
			continue;
		/* merge: rreplied[me] = (rreplied[me]&~((1<<j)))(2459, 2451, 2459) */
		reached[0][2451] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = (((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])& ~((1<<((int)((P0 *)_this)->j))));
#ifdef VAR_RANGES
		logval("rreplied[Agent:me]", ((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2459, 2455, 2459) */
		reached[0][2455] = 1;
		;
		/* merge: j = (j+1)(2459, 2456, 2459) */
		reached[0][2456] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2460, 2459) */
		reached[0][2460] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 838: // STATE 2453 - protocol.pml:144 - [(1)] (2459:0:1 - 1)
		IfNotBlocked
		reached[0][2453] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2459, 2455, 2459) */
		reached[0][2455] = 1;
		;
		/* merge: j = (j+1)(2459, 2456, 2459) */
		reached[0][2456] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2460, 2459) */
		reached[0][2460] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 839: // STATE 2456 - protocol.pml:146 - [j = (j+1)] (0:2459:1 - 3)
		IfNotBlocked
		reached[0][2456] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2460, 2459) */
		reached[0][2460] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 840: // STATE 2462 - protocol.pml:150 - [(((me>=2)&&(((3&~(rreplied[me]))>>((me/2)-1))&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2462] = 1;
		if (!(((((int)((P0 *)_this)->me)>=2)&&(((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))>>((((int)((P0 *)_this)->me)/2)-1))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 841: // STATE 2463 - protocol.pml:211 - [chi = ( (1) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2463] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (1) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 842: // STATE 2464 - protocol.pml:213 - [(1)] (2489:0:2 - 1)
		IfNotBlocked
		reached[0][2464] = 1;
		if (!(1))
			continue;
		/* merge: rresends[me] = 1(2489, 2465, 2489) */
		reached[0][2465] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2489, 2469, 2489) */
		reached[0][2469] = 1;
		;
		/* merge: i = 2(2489, 2470, 2489) */
		reached[0][2470] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2490, 2489) */
		reached[0][2490] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 843: // STATE 2467 - protocol.pml:214 - [requested[me] = 1] (0:2489:2 - 1)
		IfNotBlocked
		reached[0][2467] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2489, 2469, 2489) */
		reached[0][2469] = 1;
		;
		/* merge: i = 2(2489, 2470, 2489) */
		reached[0][2470] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2490, 2489) */
		reached[0][2490] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 844: // STATE 2470 - protocol.pml:216 - [i = 2] (0:2489:1 - 3)
		IfNotBlocked
		reached[0][2470] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2490, 2489) */
		reached[0][2490] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 845: // STATE 2471 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2471] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 846: // STATE 2472 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2472] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 847: // STATE 2473 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2475:0:0 - 1)
		IfNotBlocked
		reached[0][2473] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2474, 2475) */
		reached[0][2474] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 848: // STATE 2475 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (2489:0:2 - 1)
		IfNotBlocked
		reached[0][2475] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(2489, 2476, 2489) */
		reached[0][2476] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2489, 2480, 2489) */
		reached[0][2480] = 1;
		;
		/* merge: .(goto)(2489, 2485, 2489) */
		reached[0][2485] = 1;
		;
		/* merge: i = (i+1)(2489, 2486, 2489) */
		reached[0][2486] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2490, 2489) */
		reached[0][2490] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 849: // STATE 2478 - protocol.pml:124 - [(1)] (2489:0:1 - 1)
		IfNotBlocked
		reached[0][2478] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2489, 2480, 2489) */
		reached[0][2480] = 1;
		;
		/* merge: .(goto)(2489, 2485, 2489) */
		reached[0][2485] = 1;
		;
		/* merge: i = (i+1)(2489, 2486, 2489) */
		reached[0][2486] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2490, 2489) */
		reached[0][2490] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 850: // STATE 2483 - protocol.pml:221 - [(1)] (2489:0:1 - 1)
		IfNotBlocked
		reached[0][2483] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2489, 2485, 2489) */
		reached[0][2485] = 1;
		;
		/* merge: i = (i+1)(2489, 2486, 2489) */
		reached[0][2486] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2490, 2489) */
		reached[0][2490] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 851: // STATE 2486 - protocol.pml:223 - [i = (i+1)] (0:2489:1 - 5)
		IfNotBlocked
		reached[0][2486] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2490, 2489) */
		reached[0][2490] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 852: // STATE 2497 - protocol.pml:153 - [((me>=2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2497] = 1;
		if (!((((int)((P0 *)_this)->me)>=2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 853: // STATE 2498 - protocol.pml:156 - [(((me<2)&&served[((me*2)+me)]))] (2505:0:2 - 1)
		IfNotBlocked
		reached[0][2498] = 1;
		if (!(((((int)((P0 *)_this)->me)<2)&&((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->me)), 12) ]))))
			continue;
		/* merge: served[((me*2)+me)] = 0(2505, 2499, 2505) */
		reached[0][2499] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->me)), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->me), 12) ] = 0;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+Agent:me)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->me)), 12) ]));
#endif
		;
		/* merge: hreplied[((me*2)+me)] = 0(2505, 2500, 2505) */
		reached[0][2500] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->me)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->me), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:me)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->me)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 854: // STATE 2501 - protocol.pml:160 - [((!(served[((me*2)+0)])&&!(served[((me*2)+1)])))] (2615:0:2 - 1)
		IfNotBlocked
		reached[0][2501] = 1;
		if (!(( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))))
			continue;
		/* merge: atprov[me] = 0(2615, 2502, 2615) */
		reached[0][2502] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2615, 2506, 2615) */
		reached[0][2506] = 1;
		;
		/* merge: .(goto)(2615, 2510, 2615) */
		reached[0][2510] = 1;
		;
		/* merge: j = 0(2615, 2511, 2615) */
		reached[0][2511] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 855: // STATE 2504 - protocol.pml:161 - [(1)] (2615:0:1 - 1)
		IfNotBlocked
		reached[0][2504] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2615, 2506, 2615) */
		reached[0][2506] = 1;
		;
		/* merge: .(goto)(2615, 2510, 2615) */
		reached[0][2510] = 1;
		;
		/* merge: j = 0(2615, 2511, 2615) */
		reached[0][2511] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 856: // STATE 2508 - protocol.pml:163 - [(1)] (2615:0:1 - 1)
		IfNotBlocked
		reached[0][2508] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2615, 2510, 2615) */
		reached[0][2510] = 1;
		;
		/* merge: j = 0(2615, 2511, 2615) */
		reached[0][2511] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 857: // STATE 2511 - protocol.pml:167 - [j = 0] (0:2615:1 - 5)
		IfNotBlocked
		reached[0][2511] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = 0;
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 858: // STATE 2512 - protocol.pml:169 - [((j<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2512] = 1;
		if (!((((int)((P0 *)_this)->j)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 859: // STATE 2513 - protocol.pml:171 - [((j==me))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2513] = 1;
		if (!((((int)((P0 *)_this)->j)==((int)((P0 *)_this)->me))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 860: // STATE 2514 - protocol.pml:266 - [ex[((me*2)+j)] = 0] (0:2615:13 - 1)
		IfNotBlocked
		reached[0][2514] = 1;
		(trpt+1)->bup.ovals = grab_ints(13);
		(trpt+1)->bup.ovals[0] = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hreq[((me*2)+j)] = 0(2615, 2515, 2615) */
		reached[0][2515] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hreq[((Agent:me*2)+Agent:j)]", ((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: dec[((me*2)+j)] = 0(2615, 2516, 2615) */
		reached[0][2516] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+Agent:j)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+j)] = 0(2615, 2517, 2615) */
		reached[0][2517] = 1;
		(trpt+1)->bup.ovals[3] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+j)] = 0(2615, 2518, 2615) */
		reached[0][2518] = 1;
		(trpt+1)->bup.ovals[4] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+Agent:j)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: cand[((me*2)+j)] = 0(2615, 2519, 2615) */
		reached[0][2519] = 1;
		(trpt+1)->bup.ovals[5] = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bfrom[((me*2)+j)] = 0(2615, 2520, 2615) */
		reached[0][2520] = 1;
		(trpt+1)->bup.ovals[6] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = 0(2615, 2521, 2615) */
		reached[0][2521] = 1;
		(trpt+1)->bup.ovals[7] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = 0(2615, 2522, 2615) */
		reached[0][2522] = 1;
		(trpt+1)->bup.ovals[8] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(2615, 2523, 2615) */
		reached[0][2523] = 1;
		(trpt+1)->bup.ovals[9] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bsent[((me*2)+j)] = 0(2615, 2524, 2615) */
		reached[0][2524] = 1;
		(trpt+1)->bup.ovals[10] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = 0(2615, 2525, 2615) */
		reached[0][2525] = 1;
		(trpt+1)->bup.ovals[11] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(2615, 2611, 2615) */
		reached[0][2611] = 1;
		;
		/* merge: j = (j+1)(2615, 2612, 2615) */
		reached[0][2612] = 1;
		(trpt+1)->bup.ovals[12] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 14 */
	case 861: // STATE 2528 - protocol.pml:173 - [cand[((me*2)+j)] = (cand[((me*2)+j)]&~((1<<me)))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2528] = 1;
		(trpt+1)->bup.oval = ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])& ~((1<<((int)((P0 *)_this)->me))));
#ifdef VAR_RANGES
		logval("cand[((Agent:me*2)+Agent:j)]", ((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 862: // STATE 2529 - protocol.pml:175 - [(((dec[((me*2)+j)]&&hw[((me*2)+j)])&&(winner[((me*2)+j)]==me)))] (2608:0:1 - 1)
		IfNotBlocked
		reached[0][2529] = 1;
		if (!(((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->me)))))
			continue;
		/* merge: hw[((me*2)+j)] = 0(0, 2530, 2608) */
		reached[0][2530] = 1;
		(trpt+1)->bup.oval = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+Agent:j)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(0, 2534, 2608) */
		reached[0][2534] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 863: // STATE 2535 - protocol.pml:179 - [((((ex[((me*2)+j)]&&!(dec[((me*2)+j)]))&&anyb[((me*2)+j)])&&(bbid[((me*2)+j)]==me)))] (2604:0:2 - 1)
		IfNotBlocked
		reached[0][2535] = 1;
		if (!((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))&&((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])==((int)((P0 *)_this)->me)))))
			continue;
		/* merge: bfrom[((me*2)+j)] = 0(2604, 2536, 2604) */
		reached[0][2536] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: anyb[((me*2)+j)] = 0(2604, 2537, 2604) */
		reached[0][2537] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 0;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 864: // STATE 2538 - protocol.pml:183 - [((bsent[((me*2)+j)]&&((cand[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2538] = 1;
		if (!((((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 865: // STATE 2539 - protocol.pml:293 - [(broken[me])] (2582:0:4 - 1)
		IfNotBlocked
		reached[0][2539] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		/* merge: cost = 3(2582, 2540, 2582) */
		reached[0][2540] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2582, 2559, 2582) */
		reached[0][2559] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2582, 2561, 2582) */
		reached[0][2561] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2582, 2562, 2582) */
		reached[0][2562] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2582, 2563, 2582) */
		reached[0][2563] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 866: // STATE 2542 - protocol.pml:296 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (2582:0:4 - 1)
		IfNotBlocked
		reached[0][2542] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: cost = ( ((fresh[me]||served[((me*2)+j)])) -> (0) : (3) )(2582, 2543, 2582) */
		reached[0][2543] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = ( ((((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))) ? (0) : (3) );
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2582, 2557, 2582) */
		reached[0][2557] = 1;
		;
		/* merge: .(goto)(2582, 2559, 2582) */
		reached[0][2559] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2582, 2561, 2582) */
		reached[0][2561] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2582, 2562, 2582) */
		reached[0][2562] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2582, 2563, 2582) */
		reached[0][2563] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 867: // STATE 2545 - protocol.pml:300 - [(((hloc[me]==2)&&fresh[me]))] (2582:0:4 - 1)
		IfNotBlocked
		reached[0][2545] = 1;
		if (!(((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))))
			continue;
		/* merge: cost = 0(2582, 2546, 2582) */
		reached[0][2546] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 0;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2582, 2555, 2582) */
		reached[0][2555] = 1;
		;
		/* merge: .(goto)(2582, 2557, 2582) */
		reached[0][2557] = 1;
		;
		/* merge: .(goto)(2582, 2559, 2582) */
		reached[0][2559] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2582, 2561, 2582) */
		reached[0][2561] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2582, 2562, 2582) */
		reached[0][2562] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2582, 2563, 2582) */
		reached[0][2563] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 868: // STATE 2547 - protocol.pml:301 - [((hloc[me]!=0))] (2582:0:4 - 1)
		IfNotBlocked
		reached[0][2547] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0)))
			continue;
		/* merge: cost = 3(2582, 2548, 2582) */
		reached[0][2548] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 3;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2582, 2555, 2582) */
		reached[0][2555] = 1;
		;
		/* merge: .(goto)(2582, 2557, 2582) */
		reached[0][2557] = 1;
		;
		/* merge: .(goto)(2582, 2559, 2582) */
		reached[0][2559] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2582, 2561, 2582) */
		reached[0][2561] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2582, 2562, 2582) */
		reached[0][2562] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2582, 2563, 2582) */
		reached[0][2563] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 869: // STATE 2550 - protocol.pml:302 - [cost = 1] (0:2582:4 - 1)
		IfNotBlocked
		reached[0][2550] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 1;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2582, 2553, 2582) */
		reached[0][2553] = 1;
		;
		/* merge: .(goto)(2582, 2555, 2582) */
		reached[0][2555] = 1;
		;
		/* merge: .(goto)(2582, 2557, 2582) */
		reached[0][2557] = 1;
		;
		/* merge: .(goto)(2582, 2559, 2582) */
		reached[0][2559] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2582, 2561, 2582) */
		reached[0][2561] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2582, 2562, 2582) */
		reached[0][2562] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2582, 2563, 2582) */
		reached[0][2563] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 870: // STATE 2551 - protocol.pml:302 - [cost = 2] (0:2582:4 - 1)
		IfNotBlocked
		reached[0][2551] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)((P0 *)_this)->cost);
		((P0 *)_this)->cost = 2;
#ifdef VAR_RANGES
		logval("Agent:cost", ((int)((P0 *)_this)->cost));
#endif
		;
		/* merge: .(goto)(2582, 2553, 2582) */
		reached[0][2553] = 1;
		;
		/* merge: .(goto)(2582, 2555, 2582) */
		reached[0][2555] = 1;
		;
		/* merge: .(goto)(2582, 2557, 2582) */
		reached[0][2557] = 1;
		;
		/* merge: .(goto)(2582, 2559, 2582) */
		reached[0][2559] = 1;
		;
		/* merge: bsent[((me*2)+j)] = 1(2582, 2561, 2582) */
		reached[0][2561] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2582, 2562, 2582) */
		reached[0][2562] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2582, 2563, 2582) */
		reached[0][2563] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 8 */
	case 871: // STATE 2561 - protocol.pml:311 - [bsent[((me*2)+j)] = 1] (0:2582:3 - 10)
		IfNotBlocked
		reached[0][2561] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("bsent[((Agent:me*2)+Agent:j)]", ((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: mserv[((me*2)+j)] = (cost==0)(2582, 2562, 2582) */
		reached[0][2562] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)((P0 *)_this)->cost)==0);
#ifdef VAR_RANGES
		logval("mserv[((Agent:me*2)+Agent:j)]", ((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: i = 2(2582, 2563, 2582) */
		reached[0][2563] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 872: // STATE 2564 - protocol.pml:315 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2564] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 873: // STATE 2565 - protocol.pml:315 - [(((i!=me)&&((cand[((me*2)+j)]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2565] = 1;
		if (!(((((int)((P0 *)_this)->i)!=((int)((P0 *)_this)->me))&&((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 874: // STATE 2566 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2568:0:0 - 1)
		IfNotBlocked
		reached[0][2566] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2567, 2568) */
		reached[0][2567] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 875: // STATE 2568 - protocol.pml:122 - [link[((me*6)+i)]!4,j,cost] (2582:0:2 - 1)
		IfNotBlocked
		reached[0][2568] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 4); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->j)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->cost)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 4, ((int)((P0 *)_this)->j), ((int)((P0 *)_this)->cost), 3);
		/* merge: inq[i] = (inq[i]+1)(2582, 2569, 2582) */
		reached[0][2569] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2582, 2573, 2582) */
		reached[0][2573] = 1;
		;
		/* merge: .(goto)(2582, 2578, 2582) */
		reached[0][2578] = 1;
		;
		/* merge: i = (i+1)(2582, 2579, 2582) */
		reached[0][2579] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 876: // STATE 2571 - protocol.pml:124 - [(1)] (2582:0:1 - 1)
		IfNotBlocked
		reached[0][2571] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2582, 2573, 2582) */
		reached[0][2573] = 1;
		;
		/* merge: .(goto)(2582, 2578, 2582) */
		reached[0][2578] = 1;
		;
		/* merge: i = (i+1)(2582, 2579, 2582) */
		reached[0][2579] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 877: // STATE 2576 - protocol.pml:316 - [(1)] (2582:0:1 - 1)
		IfNotBlocked
		reached[0][2576] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2582, 2578, 2582) */
		reached[0][2578] = 1;
		;
		/* merge: i = (i+1)(2582, 2579, 2582) */
		reached[0][2579] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 878: // STATE 2579 - protocol.pml:316 - [i = (i+1)] (0:2582:1 - 5)
		IfNotBlocked
		reached[0][2579] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2583, 2582) */
		reached[0][2583] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 879: // STATE 2585 - protocol.pml:273 - [ex[((me*2)+j)] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2585] = 1;
		(trpt+1)->bup.oval = ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("ex[((Agent:me*2)+Agent:j)]", ((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 880: // STATE 2586 - protocol.pml:275 - [((dec[((me*2)+j)]||((bfrom[((me*2)+j)]>>me)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2586] = 1;
		if (!((((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])||((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])>>((int)((P0 *)_this)->me))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 881: // STATE 2587 - protocol.pml:275 - [(1)] (2615:0:1 - 1)
		IfNotBlocked
		reached[0][2587] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2615, 2599, 2615) */
		reached[0][2599] = 1;
		;
		/* merge: .(goto)(2615, 2605, 2615) */
		reached[0][2605] = 1;
		;
		/* merge: .(goto)(2615, 2609, 2615) */
		reached[0][2609] = 1;
		;
		/* merge: .(goto)(2615, 2611, 2615) */
		reached[0][2611] = 1;
		;
		/* merge: j = (j+1)(2615, 2612, 2615) */
		reached[0][2612] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 882: // STATE 2589 - protocol.pml:277 - [bfrom[((me*2)+j)] = (bfrom[((me*2)+j)]|(1<<me))] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2589] = 1;
		(trpt+1)->bup.oval = ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = (((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])|(1<<((int)((P0 *)_this)->me)));
#ifdef VAR_RANGES
		logval("bfrom[((Agent:me*2)+Agent:j)]", ((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 883: // STATE 2590 - protocol.pml:280 - [(((!(anyb[((me*2)+j)])||(cost<bcost[((me*2)+j)]))||((cost==bcost[((me*2)+j)])&&(me<bbid[((me*2)+j)]))))] (2615:0:4 - 1)
		IfNotBlocked
		reached[0][2590] = 1;
		if (!((( !(((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))||(((int)((P0 *)_this)->cost)<((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ])))||((((int)((P0 *)_this)->cost)==((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))&&(((int)((P0 *)_this)->me)<((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]))))))
			continue;
		/* merge: anyb[((me*2)+j)] = 1(2615, 2591, 2615) */
		reached[0][2591] = 1;
		(trpt+1)->bup.ovals = grab_ints(4);
		(trpt+1)->bup.ovals[0] = ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = 1;
#ifdef VAR_RANGES
		logval("anyb[((Agent:me*2)+Agent:j)]", ((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bcost[((me*2)+j)] = cost(2615, 2592, 2615) */
		reached[0][2592] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->cost);
#ifdef VAR_RANGES
		logval("bcost[((Agent:me*2)+Agent:j)]", ((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: bbid[((me*2)+j)] = me(2615, 2593, 2615) */
		reached[0][2593] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]);
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = ((int)((P0 *)_this)->me);
#ifdef VAR_RANGES
		logval("bbid[((Agent:me*2)+Agent:j)]", ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->j)), 12) ]));
#endif
		;
		/* merge: .(goto)(2615, 2597, 2615) */
		reached[0][2597] = 1;
		;
		/* merge: .(goto)(2615, 2599, 2615) */
		reached[0][2599] = 1;
		;
		/* merge: .(goto)(2615, 2605, 2615) */
		reached[0][2605] = 1;
		;
		/* merge: .(goto)(2615, 2609, 2615) */
		reached[0][2609] = 1;
		;
		/* merge: .(goto)(2615, 2611, 2615) */
		reached[0][2611] = 1;
		;
		/* merge: j = (j+1)(2615, 2612, 2615) */
		reached[0][2612] = 1;
		(trpt+1)->bup.ovals[3] = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 10 */
	case 884: // STATE 2595 - protocol.pml:284 - [(1)] (2615:0:1 - 1)
		IfNotBlocked
		reached[0][2595] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2615, 2597, 2615) */
		reached[0][2597] = 1;
		;
		/* merge: .(goto)(2615, 2599, 2615) */
		reached[0][2599] = 1;
		;
		/* merge: .(goto)(2615, 2605, 2615) */
		reached[0][2605] = 1;
		;
		/* merge: .(goto)(2615, 2609, 2615) */
		reached[0][2609] = 1;
		;
		/* merge: .(goto)(2615, 2611, 2615) */
		reached[0][2611] = 1;
		;
		/* merge: j = (j+1)(2615, 2612, 2615) */
		reached[0][2612] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 7 */
	case 885: // STATE 2603 - protocol.pml:184 - [(1)] (2615:0:1 - 1)
		IfNotBlocked
		reached[0][2603] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2615, 2605, 2615) */
		reached[0][2605] = 1;
		;
		/* merge: .(goto)(2615, 2609, 2615) */
		reached[0][2609] = 1;
		;
		/* merge: .(goto)(2615, 2611, 2615) */
		reached[0][2611] = 1;
		;
		/* merge: j = (j+1)(2615, 2612, 2615) */
		reached[0][2612] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 886: // STATE 2607 - protocol.pml:186 - [(1)] (2615:0:1 - 1)
		IfNotBlocked
		reached[0][2607] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2615, 2609, 2615) */
		reached[0][2609] = 1;
		;
		/* merge: .(goto)(2615, 2611, 2615) */
		reached[0][2611] = 1;
		;
		/* merge: j = (j+1)(2615, 2612, 2615) */
		reached[0][2612] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 887: // STATE 2612 - protocol.pml:189 - [j = (j+1)] (0:2615:1 - 11)
		IfNotBlocked
		reached[0][2612] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->j);
		((P0 *)_this)->j = (((int)((P0 *)_this)->j)+1);
#ifdef VAR_RANGES
		logval("Agent:j", ((int)((P0 *)_this)->j));
#endif
		;
		/* merge: .(goto)(0, 2616, 2615) */
		reached[0][2616] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 888: // STATE 2626 - protocol.pml:449 - [crashed[me] = 1] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2626] = 1;
		(trpt+1)->bup.oval = ((int)now.crashed[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.crashed[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("crashed[Agent:me]", ((int)now.crashed[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 889: // STATE 2630 - protocol.pml:486 - [(crashed[me])] (3000:0:1 - 1)
		IfNotBlocked
		reached[0][2630] = 1;
		if (!(((int)now.crashed[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		if (TstOnly) return 1; /* TT */
		/* dead 1: me */  (trpt+1)->bup.oval = ((P0 *)_this)->me;
#ifdef HAS_CODE
		if (!readtrail)
#endif
			((P0 *)_this)->me = 0;
		/* merge: goto dead(0, 2631, 3000) */
		reached[0][2631] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 890: // STATE 2633 - protocol.pml:486 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2633] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(0, 2635, 2997) */
		reached[0][2635] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 891: // STATE 2637 - protocol.pml:488 - [((((me<2)&&!(broken[me]))&&!(requested[me])))] (2668:0:1 - 1)
		IfNotBlocked
		reached[0][2637] = 1;
		if (!((((((int)((P0 *)_this)->me)<2)&& !(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))&& !(((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ])))))
			continue;
		/* merge: ractive[me] = 1(0, 2638, 2668) */
		reached[0][2638] = 1;
		(trpt+1)->bup.oval = ((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.ractive[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("ractive[Agent:me]", ((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 892: // STATE 2639 - protocol.pml:211 - [chi = ( (0) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2639] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (0) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 893: // STATE 2641 - protocol.pml:213 - [rresends[me] = 1] (0:2665:2 - 1)
		IfNotBlocked
		reached[0][2641] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2665, 2645, 2665) */
		reached[0][2645] = 1;
		;
		/* merge: i = 2(2665, 2646, 2665) */
		reached[0][2646] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2666, 2665) */
		reached[0][2666] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 894: // STATE 2643 - protocol.pml:214 - [requested[me] = 1] (0:2665:2 - 1)
		IfNotBlocked
		reached[0][2643] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2665, 2645, 2665) */
		reached[0][2645] = 1;
		;
		/* merge: i = 2(2665, 2646, 2665) */
		reached[0][2646] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2666, 2665) */
		reached[0][2666] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 895: // STATE 2646 - protocol.pml:216 - [i = 2] (0:2665:1 - 3)
		IfNotBlocked
		reached[0][2646] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2666, 2665) */
		reached[0][2666] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 896: // STATE 2647 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2647] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 897: // STATE 2648 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2648] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 898: // STATE 2649 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2651:0:0 - 1)
		IfNotBlocked
		reached[0][2649] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2650, 2651) */
		reached[0][2650] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 899: // STATE 2651 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (2665:0:2 - 1)
		IfNotBlocked
		reached[0][2651] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(2665, 2652, 2665) */
		reached[0][2652] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2665, 2656, 2665) */
		reached[0][2656] = 1;
		;
		/* merge: .(goto)(2665, 2661, 2665) */
		reached[0][2661] = 1;
		;
		/* merge: i = (i+1)(2665, 2662, 2665) */
		reached[0][2662] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2666, 2665) */
		reached[0][2666] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 900: // STATE 2654 - protocol.pml:124 - [(1)] (2665:0:1 - 1)
		IfNotBlocked
		reached[0][2654] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2665, 2656, 2665) */
		reached[0][2656] = 1;
		;
		/* merge: .(goto)(2665, 2661, 2665) */
		reached[0][2661] = 1;
		;
		/* merge: i = (i+1)(2665, 2662, 2665) */
		reached[0][2662] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2666, 2665) */
		reached[0][2666] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 901: // STATE 2659 - protocol.pml:221 - [(1)] (2665:0:1 - 1)
		IfNotBlocked
		reached[0][2659] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2665, 2661, 2665) */
		reached[0][2661] = 1;
		;
		/* merge: i = (i+1)(2665, 2662, 2665) */
		reached[0][2662] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2666, 2665) */
		reached[0][2666] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 902: // STATE 2662 - protocol.pml:223 - [i = (i+1)] (0:2665:1 - 5)
		IfNotBlocked
		reached[0][2662] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2666, 2665) */
		reached[0][2666] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 903: // STATE 2670 - protocol.pml:491 - [(((((((me<2)&&!(broken[me]))&&ractive[me])&&(rreplied[me]!=3))&&((((((crashed[0]||(inq[0]==0))&&(crashed[1]||(inq[1]==0)))&&(crashed[2]||(inq[2]==0)))&&(crashed[3]||(inq[3]==0)))&&(crashed[4]||(inq[4]==0)))&&(crashed[5]||(inq[5]==0))))&&(((!((((ex[((2*2)+me)]&&hreq[((2*2)+me)])&&!(dec[((2*2)+me)]))&&!(crashed[2])))&&!((((ex[((3*2)+me)]&&hreq[((3*2)+me)])&&!(dec[((3*2)+me)]))&&!(crashed[3]))))&&!((((ex[((4*2)+me)]&&hreq[((4*2)+me)])&&!(dec[((4*2)+me)]))&&!(crashed[4]))))&&!((((ex[((5*2)+me)]&&hreq[((5*2)+me)])&&!(dec[((5*2)+me)]))&&!(crashed[5]))))))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2670] = 1;
		if (!(((((((((int)((P0 *)_this)->me)<2)&& !(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&&(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])!=3))&&((((((((int)now.crashed[0])||(((int)now.inq[0])==0))&&(((int)now.crashed[1])||(((int)now.inq[1])==0)))&&(((int)now.crashed[2])||(((int)now.inq[2])==0)))&&(((int)now.crashed[3])||(((int)now.inq[3])==0)))&&(((int)now.crashed[4])||(((int)now.inq[4])==0)))&&(((int)now.crashed[5])||(((int)now.inq[5])==0))))&&((( !((((((int)now.ex[ Index(((2*2)+((int)((P0 *)_this)->me)), 12) ])&&((int)now.hreq[ Index(((2*2)+((int)((P0 *)_this)->me)), 12) ]))&& !(((int)now.dec[ Index(((2*2)+((int)((P0 *)_this)->me)), 12) ])))&& !(((int)now.crashed[2]))))&& !((((((int)now.ex[ Index(((3*2)+((int)((P0 *)_this)->me)), 12) ])&&((int)now.hreq[ Index(((3*2)+((int)((P0 *)_this)->me)), 12) ]))&& !(((int)now.dec[ Index(((3*2)+((int)((P0 *)_this)->me)), 12) ])))&& !(((int)now.crashed[3])))))&& !((((((int)now.ex[ Index(((4*2)+((int)((P0 *)_this)->me)), 12) ])&&((int)now.hreq[ Index(((4*2)+((int)((P0 *)_this)->me)), 12) ]))&& !(((int)now.dec[ Index(((4*2)+((int)((P0 *)_this)->me)), 12) ])))&& !(((int)now.crashed[4])))))&& !((((((int)now.ex[ Index(((5*2)+((int)((P0 *)_this)->me)), 12) ])&&((int)now.hreq[ Index(((5*2)+((int)((P0 *)_this)->me)), 12) ]))&& !(((int)now.dec[ Index(((5*2)+((int)((P0 *)_this)->me)), 12) ])))&& !(((int)now.crashed[5]))))))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 904: // STATE 2671 - protocol.pml:211 - [chi = ( (1) -> ((3&~(rreplied[me]))) : (3) )] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2671] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->chi);
		((P0 *)_this)->chi = ( (1) ? ((3& ~(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])))) : (3) );
#ifdef VAR_RANGES
		logval("Agent:chi", ((int)((P0 *)_this)->chi));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 905: // STATE 2672 - protocol.pml:213 - [(1)] (2697:0:2 - 1)
		IfNotBlocked
		reached[0][2672] = 1;
		if (!(1))
			continue;
		/* merge: rresends[me] = 1(2697, 2673, 2697) */
		reached[0][2673] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rresends[Agent:me]", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2697, 2677, 2697) */
		reached[0][2677] = 1;
		;
		/* merge: i = 2(2697, 2678, 2697) */
		reached[0][2678] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2698, 2697) */
		reached[0][2698] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 906: // STATE 2675 - protocol.pml:214 - [requested[me] = 1] (0:2697:2 - 1)
		IfNotBlocked
		reached[0][2675] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.requested[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("requested[Agent:me]", ((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(2697, 2677, 2697) */
		reached[0][2677] = 1;
		;
		/* merge: i = 2(2697, 2678, 2697) */
		reached[0][2678] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2698, 2697) */
		reached[0][2698] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 907: // STATE 2678 - protocol.pml:216 - [i = 2] (0:2697:1 - 3)
		IfNotBlocked
		reached[0][2678] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2698, 2697) */
		reached[0][2698] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 908: // STATE 2679 - protocol.pml:218 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2679] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 909: // STATE 2680 - protocol.pml:220 - [((((chi>>((i/2)-1))&1)&&!(kf[((me*6)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2680] = 1;
		if (!((((((int)((P0 *)_this)->chi)>>((((int)((P0 *)_this)->i)/2)-1))&1)&& !(((int)now.kf[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 910: // STATE 2681 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2683:0:0 - 1)
		IfNotBlocked
		reached[0][2681] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2682, 2683) */
		reached[0][2682] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 911: // STATE 2683 - protocol.pml:122 - [link[((me*6)+i)]!5,chi,rresends[me]] (2697:0:2 - 1)
		IfNotBlocked
		reached[0][2683] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 5); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->chi)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ])); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 5, ((int)((P0 *)_this)->chi), ((int)now.rresends[ Index(((int)((P0 *)_this)->me), 2) ]), 3);
		/* merge: inq[i] = (inq[i]+1)(2697, 2684, 2697) */
		reached[0][2684] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2697, 2688, 2697) */
		reached[0][2688] = 1;
		;
		/* merge: .(goto)(2697, 2693, 2697) */
		reached[0][2693] = 1;
		;
		/* merge: i = (i+1)(2697, 2694, 2697) */
		reached[0][2694] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2698, 2697) */
		reached[0][2698] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 912: // STATE 2686 - protocol.pml:124 - [(1)] (2697:0:1 - 1)
		IfNotBlocked
		reached[0][2686] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2697, 2688, 2697) */
		reached[0][2688] = 1;
		;
		/* merge: .(goto)(2697, 2693, 2697) */
		reached[0][2693] = 1;
		;
		/* merge: i = (i+1)(2697, 2694, 2697) */
		reached[0][2694] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2698, 2697) */
		reached[0][2698] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 913: // STATE 2691 - protocol.pml:221 - [(1)] (2697:0:1 - 1)
		IfNotBlocked
		reached[0][2691] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2697, 2693, 2697) */
		reached[0][2693] = 1;
		;
		/* merge: i = (i+1)(2697, 2694, 2697) */
		reached[0][2694] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2698, 2697) */
		reached[0][2698] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 914: // STATE 2694 - protocol.pml:223 - [i = (i+1)] (0:2697:1 - 5)
		IfNotBlocked
		reached[0][2694] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2698, 2697) */
		reached[0][2698] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 915: // STATE 2702 - protocol.pml:494 - [(((((me<2)&&!(broken[me]))&&requested[me])&&(rloc[me]==0)))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2702] = 1;
		if (!(((((((int)((P0 *)_this)->me)<2)&& !(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))&&((int)now.requested[ Index(((int)((P0 *)_this)->me), 2) ]))&&(((int)now.rloc[ Index(((int)((P0 *)_this)->me), 2) ])==0))))
			continue;
		/* merge: rloc[me] = 1(0, 2703, 2997) */
		reached[0][2703] = 1;
		(trpt+1)->bup.oval = ((int)now.rloc[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rloc[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rloc[Agent:me]", ((int)now.rloc[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 916: // STATE 2705 - protocol.pml:495 - [((((((me<2)&&!(broken[me]))&&ractive[me])&&(rloc[me]==1))&&(rreplied[me]==3)))] (2997:0:2 - 1)
		IfNotBlocked
		reached[0][2705] = 1;
		if (!((((((((int)((P0 *)_this)->me)<2)&& !(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&&(((int)now.rloc[ Index(((int)((P0 *)_this)->me), 2) ])==1))&&(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])==3))))
			continue;
		/* merge: rloc[me] = 2(2997, 2706, 2997) */
		reached[0][2706] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.rloc[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rloc[ Index(((P0 *)_this)->me, 2) ] = 2;
#ifdef VAR_RANGES
		logval("rloc[Agent:me]", ((int)now.rloc[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: rinside[me] = 1(2997, 2707, 2997) */
		reached[0][2707] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rinside[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rinside[Agent:me]", ((int)now.rinside[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 917: // STATE 2709 - protocol.pml:497 - [((((((me<2)&&!(broken[me]))&&ractive[me])&&(rloc[me]==2))&&(rreplied[me]==3)))] (2735:0:1 - 1)
		IfNotBlocked
		reached[0][2709] = 1;
		if (!((((((((int)((P0 *)_this)->me)<2)&& !(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))&&((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]))&&(((int)now.rloc[ Index(((int)((P0 *)_this)->me), 2) ])==2))&&(((int)now.rreplied[ Index(((int)((P0 *)_this)->me), 2) ])==3))))
			continue;
		/* merge: rloc[me] = 3(0, 2710, 2735) */
		reached[0][2710] = 1;
		(trpt+1)->bup.oval = ((int)now.rloc[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rloc[ Index(((P0 *)_this)->me, 2) ] = 3;
#ifdef VAR_RANGES
		logval("rloc[Agent:me]", ((int)now.rloc[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 918: // STATE 2711 - protocol.pml:250 - [i = 2] (0:0:1 - 1)
		IfNotBlocked
		reached[0][2711] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 2;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		_m = 3; goto P999; /* 0 */
	case 919: // STATE 2712 - protocol.pml:252 - [((i<6))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2712] = 1;
		if (!((((int)((P0 *)_this)->i)<6)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 920: // STATE 2713 - protocol.pml:254 - [(((rhelper[((me*2)+((i/2)-1))]==i)||((rextra[me]>>i)&1)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2713] = 1;
		if (!(((((int)now.rhelper[ Index(((((int)((P0 *)_this)->me)*2)+((((int)((P0 *)_this)->i)/2)-1)), 4) ])==((int)((P0 *)_this)->i))||((((int)now.rextra[ Index(((int)((P0 *)_this)->me), 2) ])>>((int)((P0 *)_this)->i))&1))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 921: // STATE 2714 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2716:0:0 - 1)
		IfNotBlocked
		reached[0][2714] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2715, 2716) */
		reached[0][2715] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 922: // STATE 2716 - protocol.pml:122 - [link[((me*6)+i)]!2,me,0] (2730:0:2 - 1)
		IfNotBlocked
		reached[0][2716] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 2); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->me)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 2, ((int)((P0 *)_this)->me), 0, 3);
		/* merge: inq[i] = (inq[i]+1)(2730, 2717, 2730) */
		reached[0][2717] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2730, 2721, 2730) */
		reached[0][2721] = 1;
		;
		/* merge: .(goto)(2730, 2726, 2730) */
		reached[0][2726] = 1;
		;
		/* merge: i = (i+1)(2730, 2727, 2730) */
		reached[0][2727] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2731, 2730) */
		reached[0][2731] = 1;
		;
		_m = 2; goto P999; /* 5 */
	case 923: // STATE 2719 - protocol.pml:124 - [(1)] (2730:0:1 - 1)
		IfNotBlocked
		reached[0][2719] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2730, 2721, 2730) */
		reached[0][2721] = 1;
		;
		/* merge: .(goto)(2730, 2726, 2730) */
		reached[0][2726] = 1;
		;
		/* merge: i = (i+1)(2730, 2727, 2730) */
		reached[0][2727] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2731, 2730) */
		reached[0][2731] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 924: // STATE 2724 - protocol.pml:255 - [(1)] (2730:0:1 - 1)
		IfNotBlocked
		reached[0][2724] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2730, 2726, 2730) */
		reached[0][2726] = 1;
		;
		/* merge: i = (i+1)(2730, 2727, 2730) */
		reached[0][2727] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2731, 2730) */
		reached[0][2731] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 925: // STATE 2727 - protocol.pml:257 - [i = (i+1)] (0:2730:1 - 5)
		IfNotBlocked
		reached[0][2727] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2731, 2730) */
		reached[0][2731] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 926: // STATE 2733 - protocol.pml:260 - [ractive[me] = 0] (0:2997:2 - 3)
		IfNotBlocked
		reached[0][2733] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.ractive[ Index(((P0 *)_this)->me, 2) ] = 0;
#ifdef VAR_RANGES
		logval("ractive[Agent:me]", ((int)now.ractive[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: rdone[me] = 1(2997, 2734, 2997) */
		reached[0][2734] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.rdone[ Index(((int)((P0 *)_this)->me), 2) ]);
		now.rdone[ Index(((P0 *)_this)->me, 2) ] = 1;
#ifdef VAR_RANGES
		logval("rdone[Agent:me]", ((int)now.rdone[ Index(((int)((P0 *)_this)->me), 2) ]));
#endif
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 927: // STATE 2737 - protocol.pml:500 - [(((me>=2)&&(((ex[((me*2)+0)]&&!(dec[((me*2)+0)]))&&hreq[((me*2)+0)])&&(((bfrom[((me*2)+0)]&cand[((me*2)+0)])==cand[((me*2)+0)])||(((((((cand[((me*2)+0)]&~(bfrom[((me*2)+0)]))>>2)&(1==0))||((crashed[2]||broken[2])&&(len(link[((2*6)+me)])==0)))&&((((cand[((me*2)+0)]&~(bfrom[((me*2)+0)]))>>3)&(1==0))||((crashed[3]||broken[3])&&(len(link[((3*6)+me)])==0))))&&((((cand[((me*2)+0)]&~(bfrom[((me*2)+0)]))>>4)&(1==0))||((crashed[4]||broken[4])&&(len(link[((4*6)+me)])==0))))&&((((cand[((me*2)+0)]&~(bfrom[((me*2)+0)]))>>5)&(1==0))||((crashed[5]||broken[5])&&(len(link[((5*6)+me)])==0))))))))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2737] = 1;
		if (!(((((int)((P0 *)_this)->me)>=2)&&(((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])))&&((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&&(((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])&((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))==((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))||(((((((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])& ~(((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])))>>2)&(1==0))||((((int)now.crashed[2])||((int)now.broken[2]))&&(q_len(now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ])==0)))&&((((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])& ~(((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])))>>3)&(1==0))||((((int)now.crashed[3])||((int)now.broken[3]))&&(q_len(now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ])==0))))&&((((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])& ~(((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])))>>4)&(1==0))||((((int)now.crashed[4])||((int)now.broken[4]))&&(q_len(now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ])==0))))&&((((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])& ~(((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])))>>5)&(1==0))||((((int)now.crashed[5])||((int)now.broken[5]))&&(q_len(now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ])==0)))))))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 928: // STATE 2738 - protocol.pml:409 - [dec[((me*2)+0)] = 1] (0:2842:3 - 1)
		IfNotBlocked
		reached[0][2738] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+0)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+0)] = (anyb[((me*2)+0)]&&(bcost[((me*2)+0)]!=3))(2842, 2739, 2842) */
		reached[0][2739] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+0), 12) ] = (((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])&&(((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])!=3));
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+0)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+0)] = bbid[((me*2)+0)](2842, 2740, 2842) */
		reached[0][2740] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+0), 12) ] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+0)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 929: // STATE 2741 - protocol.pml:412 - [((hw[((me*2)+0)]&&(winner[((me*2)+0)]==me)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2741] = 1;
		if (!((((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])==((int)((P0 *)_this)->me)))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 930: // STATE 2742 - protocol.pml:370 - [(broken[me])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2742] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 931: // STATE 2743 - protocol.pml:370 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2743] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2838, 2997) */
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 932: // STATE 2838 - protocol.pml:394 - [.(goto)] (0:2997:0 - 17)
		IfNotBlocked
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 933: // STATE 2744 - protocol.pml:371 - [(((!(served[((me*2)+0)])&&!(served[((me*2)+1)]))&&(hloc[me]==2)))] (2770:0:1 - 1)
		IfNotBlocked
		reached[0][2744] = 1;
		if (!((( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))&&(((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2))))
			continue;
		/* merge: served[((me*2)+0)] = 1(0, 2745, 2770) */
		reached[0][2745] = 1;
		(trpt+1)->bup.oval = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+0)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 934: // STATE 2746 - protocol.pml:353 - [atprov[me] = 1] (0:2767:2 - 1)
		IfNotBlocked
		reached[0][2746] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: i = 0(2767, 2747, 2767) */
		reached[0][2747] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 0;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2768, 2767) */
		reached[0][2768] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 935: // STATE 2748 - protocol.pml:356 - [((i<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2748] = 1;
		if (!((((int)((P0 *)_this)->i)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 936: // STATE 2749 - protocol.pml:358 - [((served[((me*2)+i)]&&!(hreplied[((me*2)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2749] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])&& !(((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 937: // STATE 2750 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2752:0:0 - 1)
		IfNotBlocked
		reached[0][2750] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2751, 2752) */
		reached[0][2751] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 938: // STATE 2752 - protocol.pml:122 - [link[((me*6)+i)]!3,i,((me/2)-1)] (2767:0:3 - 1)
		IfNotBlocked
		reached[0][2752] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->i)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((((int)((P0 *)_this)->me)/2)-1)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 3, ((int)((P0 *)_this)->i), ((((int)((P0 *)_this)->me)/2)-1), 3);
		/* merge: inq[i] = (inq[i]+1)(2767, 2753, 2767) */
		reached[0][2753] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2767, 2757, 2767) */
		reached[0][2757] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2767, 2759, 2767) */
		reached[0][2759] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2767, 2763, 2767) */
		reached[0][2763] = 1;
		;
		/* merge: i = (i+1)(2767, 2764, 2767) */
		reached[0][2764] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2768, 2767) */
		reached[0][2768] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 939: // STATE 2755 - protocol.pml:124 - [(1)] (2767:0:2 - 1)
		IfNotBlocked
		reached[0][2755] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2767, 2757, 2767) */
		reached[0][2757] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2767, 2759, 2767) */
		reached[0][2759] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2767, 2763, 2767) */
		reached[0][2763] = 1;
		;
		/* merge: i = (i+1)(2767, 2764, 2767) */
		reached[0][2764] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2768, 2767) */
		reached[0][2768] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 940: // STATE 2759 - protocol.pml:359 - [hreplied[((me*2)+i)] = 1] (0:2767:2 - 3)
		IfNotBlocked
		reached[0][2759] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2767, 2763, 2767) */
		reached[0][2763] = 1;
		;
		/* merge: i = (i+1)(2767, 2764, 2767) */
		reached[0][2764] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2768, 2767) */
		reached[0][2768] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 941: // STATE 2761 - protocol.pml:360 - [(1)] (2767:0:1 - 1)
		IfNotBlocked
		reached[0][2761] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2767, 2763, 2767) */
		reached[0][2763] = 1;
		;
		/* merge: i = (i+1)(2767, 2764, 2767) */
		reached[0][2764] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2768, 2767) */
		reached[0][2768] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 942: // STATE 2764 - protocol.pml:362 - [i = (i+1)] (0:2767:1 - 3)
		IfNotBlocked
		reached[0][2764] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2768, 2767) */
		reached[0][2768] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 943: // STATE 2771 - protocol.pml:375 - [(served[((me*2)+0)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2771] = 1;
		if (!(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 944: // STATE 2772 - protocol.pml:377 - [(atprov[me])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2772] = 1;
		if (!(((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 945: // STATE 2773 - protocol.pml:120 - [(!(kc[((me*6)+0)]))] (2775:0:0 - 1)
		IfNotBlocked
		reached[0][2773] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+0)]))(0, 2774, 2775) */
		reached[0][2774] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ])), "(!q_full(link[((me*6)+0)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 946: // STATE 2775 - protocol.pml:122 - [link[((me*6)+0)]!3,0,((me/2)-1)] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2775] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]);
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((((int)((P0 *)_this)->me)/2)-1)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ], 0, 3, 0, ((((int)((P0 *)_this)->me)/2)-1), 3);
		/* merge: inq[0] = (inq[0]+1)(2997, 2776, 2997) */
		reached[0][2776] = 1;
		(trpt+1)->bup.oval = ((int)now.inq[0]);
		now.inq[0] = (((int)now.inq[0])+1);
#ifdef VAR_RANGES
		logval("inq[0]", ((int)now.inq[0]));
#endif
		;
		/* merge: .(goto)(2997, 2780, 2997) */
		reached[0][2780] = 1;
		;
		/* merge: .(goto)(2997, 2785, 2997) */
		reached[0][2785] = 1;
		;
		/* merge: .(goto)(2997, 2838, 2997) */
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 947: // STATE 2778 - protocol.pml:124 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2778] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2780, 2997) */
		reached[0][2780] = 1;
		;
		/* merge: .(goto)(2997, 2785, 2997) */
		reached[0][2785] = 1;
		;
		/* merge: .(goto)(2997, 2838, 2997) */
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 948: // STATE 2783 - protocol.pml:377 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2783] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2785, 2997) */
		reached[0][2785] = 1;
		;
		/* merge: .(goto)(2997, 2838, 2997) */
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 949: // STATE 2786 - protocol.pml:378 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (2801:0:1 - 1)
		IfNotBlocked
		reached[0][2786] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: served[((me*2)+0)] = 1(0, 2787, 2801) */
		reached[0][2787] = 1;
		(trpt+1)->bup.oval = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+0)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 950: // STATE 2788 - protocol.pml:381 - [(atprov[me])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2788] = 1;
		if (!(((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 951: // STATE 2789 - protocol.pml:120 - [(!(kc[((me*6)+0)]))] (2791:0:0 - 1)
		IfNotBlocked
		reached[0][2789] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+0)]))(0, 2790, 2791) */
		reached[0][2790] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ])), "(!q_full(link[((me*6)+0)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 952: // STATE 2791 - protocol.pml:122 - [link[((me*6)+0)]!3,0,((me/2)-1)] (2997:0:2 - 1)
		IfNotBlocked
		reached[0][2791] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]);
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 0); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((((int)((P0 *)_this)->me)/2)-1)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ], 0, 3, 0, ((((int)((P0 *)_this)->me)/2)-1), 3);
		/* merge: inq[0] = (inq[0]+1)(2997, 2792, 2997) */
		reached[0][2792] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[0]);
		now.inq[0] = (((int)now.inq[0])+1);
#ifdef VAR_RANGES
		logval("inq[0]", ((int)now.inq[0]));
#endif
		;
		/* merge: .(goto)(2997, 2796, 2997) */
		reached[0][2796] = 1;
		;
		/* merge: hreplied[((me*2)+0)] = 1(2997, 2798, 2997) */
		reached[0][2798] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+0)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 2802, 2997) */
		reached[0][2802] = 1;
		;
		/* merge: .(goto)(2997, 2838, 2997) */
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 7 */
	case 953: // STATE 2794 - protocol.pml:124 - [(1)] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2794] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2796, 2997) */
		reached[0][2796] = 1;
		;
		/* merge: hreplied[((me*2)+0)] = 1(2997, 2798, 2997) */
		reached[0][2798] = 1;
		(trpt+1)->bup.oval = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+0)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 2802, 2997) */
		reached[0][2802] = 1;
		;
		/* merge: .(goto)(2997, 2838, 2997) */
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 954: // STATE 2798 - protocol.pml:381 - [hreplied[((me*2)+0)] = 1] (0:2997:1 - 3)
		IfNotBlocked
		reached[0][2798] = 1;
		(trpt+1)->bup.oval = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+0)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 2802, 2997) */
		reached[0][2802] = 1;
		;
		/* merge: .(goto)(2997, 2838, 2997) */
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 955: // STATE 2800 - protocol.pml:382 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2800] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2802, 2997) */
		reached[0][2802] = 1;
		;
		/* merge: .(goto)(2997, 2838, 2997) */
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 956: // STATE 2804 - protocol.pml:386 - [served[((me*2)+0)] = 1] (0:2835:2 - 1)
		IfNotBlocked
		reached[0][2804] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+0), 12) ] = 1;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+0)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]));
#endif
		;
		/* merge: fresh[me] = 1(2835, 2805, 2835) */
		reached[0][2805] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.fresh[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("fresh[Agent:me]", ((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 957: // STATE 2806 - protocol.pml:389 - [((hloc[me]==0))] (2832:0:1 - 1)
		IfNotBlocked
		reached[0][2806] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==0)))
			continue;
		/* merge: hloc[me] = 2(0, 2807, 2832) */
		reached[0][2807] = 1;
		(trpt+1)->bup.oval = ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = 2;
#ifdef VAR_RANGES
		logval("hloc[Agent:me]", ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 958: // STATE 2808 - protocol.pml:353 - [atprov[me] = 1] (0:2829:2 - 1)
		IfNotBlocked
		reached[0][2808] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: i = 0(2829, 2809, 2829) */
		reached[0][2809] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 0;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2830, 2829) */
		reached[0][2830] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 959: // STATE 2810 - protocol.pml:356 - [((i<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2810] = 1;
		if (!((((int)((P0 *)_this)->i)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 960: // STATE 2811 - protocol.pml:358 - [((served[((me*2)+i)]&&!(hreplied[((me*2)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2811] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])&& !(((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 961: // STATE 2812 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2814:0:0 - 1)
		IfNotBlocked
		reached[0][2812] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2813, 2814) */
		reached[0][2813] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 962: // STATE 2814 - protocol.pml:122 - [link[((me*6)+i)]!3,i,((me/2)-1)] (2829:0:3 - 1)
		IfNotBlocked
		reached[0][2814] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->i)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((((int)((P0 *)_this)->me)/2)-1)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 3, ((int)((P0 *)_this)->i), ((((int)((P0 *)_this)->me)/2)-1), 3);
		/* merge: inq[i] = (inq[i]+1)(2829, 2815, 2829) */
		reached[0][2815] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2829, 2819, 2829) */
		reached[0][2819] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2829, 2821, 2829) */
		reached[0][2821] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2829, 2825, 2829) */
		reached[0][2825] = 1;
		;
		/* merge: i = (i+1)(2829, 2826, 2829) */
		reached[0][2826] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2830, 2829) */
		reached[0][2830] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 963: // STATE 2817 - protocol.pml:124 - [(1)] (2829:0:2 - 1)
		IfNotBlocked
		reached[0][2817] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2829, 2819, 2829) */
		reached[0][2819] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2829, 2821, 2829) */
		reached[0][2821] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2829, 2825, 2829) */
		reached[0][2825] = 1;
		;
		/* merge: i = (i+1)(2829, 2826, 2829) */
		reached[0][2826] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2830, 2829) */
		reached[0][2830] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 964: // STATE 2821 - protocol.pml:359 - [hreplied[((me*2)+i)] = 1] (0:2829:2 - 3)
		IfNotBlocked
		reached[0][2821] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2829, 2825, 2829) */
		reached[0][2825] = 1;
		;
		/* merge: i = (i+1)(2829, 2826, 2829) */
		reached[0][2826] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2830, 2829) */
		reached[0][2830] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 965: // STATE 2823 - protocol.pml:360 - [(1)] (2829:0:1 - 1)
		IfNotBlocked
		reached[0][2823] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2829, 2825, 2829) */
		reached[0][2825] = 1;
		;
		/* merge: i = (i+1)(2829, 2826, 2829) */
		reached[0][2826] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2830, 2829) */
		reached[0][2830] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 966: // STATE 2826 - protocol.pml:362 - [i = (i+1)] (0:2829:1 - 3)
		IfNotBlocked
		reached[0][2826] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2830, 2829) */
		reached[0][2830] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 967: // STATE 2833 - protocol.pml:391 - [(1)] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2833] = 1;
		if (!(1))
			continue;
		/* merge: hloc[me] = 1(2997, 2834, 2997) */
		reached[0][2834] = 1;
		(trpt+1)->bup.oval = ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("hloc[Agent:me]", ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2997, 2836, 2997) */
		reached[0][2836] = 1;
		;
		/* merge: .(goto)(2997, 2838, 2997) */
		reached[0][2838] = 1;
		;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 968: // STATE 2843 - protocol.pml:413 - [.(goto)] (0:2997:0 - 2)
		IfNotBlocked
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 969: // STATE 2841 - protocol.pml:412 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2841] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2843, 2997) */
		reached[0][2843] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 970: // STATE 2846 - protocol.pml:501 - [(((me>=2)&&(((ex[((me*2)+1)]&&!(dec[((me*2)+1)]))&&hreq[((me*2)+1)])&&(((bfrom[((me*2)+1)]&cand[((me*2)+1)])==cand[((me*2)+1)])||(((((((cand[((me*2)+1)]&~(bfrom[((me*2)+1)]))>>2)&(1==0))||((crashed[2]||broken[2])&&(len(link[((2*6)+me)])==0)))&&((((cand[((me*2)+1)]&~(bfrom[((me*2)+1)]))>>3)&(1==0))||((crashed[3]||broken[3])&&(len(link[((3*6)+me)])==0))))&&((((cand[((me*2)+1)]&~(bfrom[((me*2)+1)]))>>4)&(1==0))||((crashed[4]||broken[4])&&(len(link[((4*6)+me)])==0))))&&((((cand[((me*2)+1)]&~(bfrom[((me*2)+1)]))>>5)&(1==0))||((crashed[5]||broken[5])&&(len(link[((5*6)+me)])==0))))))))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2846] = 1;
		if (!(((((int)((P0 *)_this)->me)>=2)&&(((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))&&((int)now.hreq[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))&&(((((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])&((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))==((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))||(((((((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])& ~(((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))>>2)&(1==0))||((((int)now.crashed[2])||((int)now.broken[2]))&&(q_len(now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ])==0)))&&((((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])& ~(((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))>>3)&(1==0))||((((int)now.crashed[3])||((int)now.broken[3]))&&(q_len(now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ])==0))))&&((((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])& ~(((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))>>4)&(1==0))||((((int)now.crashed[4])||((int)now.broken[4]))&&(q_len(now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ])==0))))&&((((((int)now.cand[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])& ~(((int)now.bfrom[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))>>5)&(1==0))||((((int)now.crashed[5])||((int)now.broken[5]))&&(q_len(now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ])==0)))))))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 971: // STATE 2847 - protocol.pml:409 - [dec[((me*2)+1)] = 1] (0:2951:3 - 1)
		IfNotBlocked
		reached[0][2847] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.dec[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("dec[((Agent:me*2)+1)]", ((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: hw[((me*2)+1)] = (anyb[((me*2)+1)]&&(bcost[((me*2)+1)]!=3))(2951, 2848, 2951) */
		reached[0][2848] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.hw[ Index(((((P0 *)_this)->me*2)+1), 12) ] = (((int)now.anyb[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])&&(((int)now.bcost[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])!=3));
#ifdef VAR_RANGES
		logval("hw[((Agent:me*2)+1)]", ((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: winner[((me*2)+1)] = bbid[((me*2)+1)](2951, 2849, 2951) */
		reached[0][2849] = 1;
		(trpt+1)->bup.ovals[2] = ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.winner[ Index(((((P0 *)_this)->me*2)+1), 12) ] = ((int)now.bbid[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
#ifdef VAR_RANGES
		logval("winner[((Agent:me*2)+1)]", ((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 2 */
	case 972: // STATE 2850 - protocol.pml:412 - [((hw[((me*2)+1)]&&(winner[((me*2)+1)]==me)))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2850] = 1;
		if (!((((int)now.hw[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])&&(((int)now.winner[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])==((int)((P0 *)_this)->me)))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 973: // STATE 2851 - protocol.pml:370 - [(broken[me])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2851] = 1;
		if (!(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 974: // STATE 2852 - protocol.pml:370 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2852] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2947, 2997) */
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 975: // STATE 2947 - protocol.pml:394 - [.(goto)] (0:2997:0 - 17)
		IfNotBlocked
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 976: // STATE 2853 - protocol.pml:371 - [(((!(served[((me*2)+0)])&&!(served[((me*2)+1)]))&&(hloc[me]==2)))] (2879:0:1 - 1)
		IfNotBlocked
		reached[0][2853] = 1;
		if (!((( !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&& !(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))&&(((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2))))
			continue;
		/* merge: served[((me*2)+1)] = 1(0, 2854, 2879) */
		reached[0][2854] = 1;
		(trpt+1)->bup.oval = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+1)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 977: // STATE 2855 - protocol.pml:353 - [atprov[me] = 1] (0:2876:2 - 1)
		IfNotBlocked
		reached[0][2855] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: i = 0(2876, 2856, 2876) */
		reached[0][2856] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 0;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2877, 2876) */
		reached[0][2877] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 978: // STATE 2857 - protocol.pml:356 - [((i<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2857] = 1;
		if (!((((int)((P0 *)_this)->i)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 979: // STATE 2858 - protocol.pml:358 - [((served[((me*2)+i)]&&!(hreplied[((me*2)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2858] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])&& !(((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 980: // STATE 2859 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2861:0:0 - 1)
		IfNotBlocked
		reached[0][2859] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2860, 2861) */
		reached[0][2860] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 981: // STATE 2861 - protocol.pml:122 - [link[((me*6)+i)]!3,i,((me/2)-1)] (2876:0:3 - 1)
		IfNotBlocked
		reached[0][2861] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->i)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((((int)((P0 *)_this)->me)/2)-1)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 3, ((int)((P0 *)_this)->i), ((((int)((P0 *)_this)->me)/2)-1), 3);
		/* merge: inq[i] = (inq[i]+1)(2876, 2862, 2876) */
		reached[0][2862] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2876, 2866, 2876) */
		reached[0][2866] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2876, 2868, 2876) */
		reached[0][2868] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2876, 2872, 2876) */
		reached[0][2872] = 1;
		;
		/* merge: i = (i+1)(2876, 2873, 2876) */
		reached[0][2873] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2877, 2876) */
		reached[0][2877] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 982: // STATE 2864 - protocol.pml:124 - [(1)] (2876:0:2 - 1)
		IfNotBlocked
		reached[0][2864] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2876, 2866, 2876) */
		reached[0][2866] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2876, 2868, 2876) */
		reached[0][2868] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2876, 2872, 2876) */
		reached[0][2872] = 1;
		;
		/* merge: i = (i+1)(2876, 2873, 2876) */
		reached[0][2873] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2877, 2876) */
		reached[0][2877] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 983: // STATE 2868 - protocol.pml:359 - [hreplied[((me*2)+i)] = 1] (0:2876:2 - 3)
		IfNotBlocked
		reached[0][2868] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2876, 2872, 2876) */
		reached[0][2872] = 1;
		;
		/* merge: i = (i+1)(2876, 2873, 2876) */
		reached[0][2873] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2877, 2876) */
		reached[0][2877] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 984: // STATE 2870 - protocol.pml:360 - [(1)] (2876:0:1 - 1)
		IfNotBlocked
		reached[0][2870] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2876, 2872, 2876) */
		reached[0][2872] = 1;
		;
		/* merge: i = (i+1)(2876, 2873, 2876) */
		reached[0][2873] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2877, 2876) */
		reached[0][2877] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 985: // STATE 2873 - protocol.pml:362 - [i = (i+1)] (0:2876:1 - 3)
		IfNotBlocked
		reached[0][2873] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2877, 2876) */
		reached[0][2877] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 986: // STATE 2880 - protocol.pml:375 - [(served[((me*2)+1)])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2880] = 1;
		if (!(((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 987: // STATE 2881 - protocol.pml:377 - [(atprov[me])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2881] = 1;
		if (!(((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 988: // STATE 2882 - protocol.pml:120 - [(!(kc[((me*6)+1)]))] (2884:0:0 - 1)
		IfNotBlocked
		reached[0][2882] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+1)]))(0, 2883, 2884) */
		reached[0][2883] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ])), "(!q_full(link[((me*6)+1)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 989: // STATE 2884 - protocol.pml:122 - [link[((me*6)+1)]!3,1,((me/2)-1)] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2884] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]);
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 1); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((((int)((P0 *)_this)->me)/2)-1)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ], 0, 3, 1, ((((int)((P0 *)_this)->me)/2)-1), 3);
		/* merge: inq[1] = (inq[1]+1)(2997, 2885, 2997) */
		reached[0][2885] = 1;
		(trpt+1)->bup.oval = ((int)now.inq[1]);
		now.inq[1] = (((int)now.inq[1])+1);
#ifdef VAR_RANGES
		logval("inq[1]", ((int)now.inq[1]));
#endif
		;
		/* merge: .(goto)(2997, 2889, 2997) */
		reached[0][2889] = 1;
		;
		/* merge: .(goto)(2997, 2894, 2997) */
		reached[0][2894] = 1;
		;
		/* merge: .(goto)(2997, 2947, 2997) */
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 990: // STATE 2887 - protocol.pml:124 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2887] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2889, 2997) */
		reached[0][2889] = 1;
		;
		/* merge: .(goto)(2997, 2894, 2997) */
		reached[0][2894] = 1;
		;
		/* merge: .(goto)(2997, 2947, 2997) */
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 991: // STATE 2892 - protocol.pml:377 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2892] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2894, 2997) */
		reached[0][2894] = 1;
		;
		/* merge: .(goto)(2997, 2947, 2997) */
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 992: // STATE 2895 - protocol.pml:378 - [((served[((me*2)+0)]||served[((me*2)+1)]))] (2910:0:1 - 1)
		IfNotBlocked
		reached[0][2895] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))
			continue;
		/* merge: served[((me*2)+1)] = 1(0, 2896, 2910) */
		reached[0][2896] = 1;
		(trpt+1)->bup.oval = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+1)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 993: // STATE 2897 - protocol.pml:381 - [(atprov[me])] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2897] = 1;
		if (!(((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ])))
			continue;
		_m = 3; goto P999; /* 0 */
	case 994: // STATE 2898 - protocol.pml:120 - [(!(kc[((me*6)+1)]))] (2900:0:0 - 1)
		IfNotBlocked
		reached[0][2898] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+1)]))(0, 2899, 2900) */
		reached[0][2899] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ])), "(!q_full(link[((me*6)+1)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 995: // STATE 2900 - protocol.pml:122 - [link[((me*6)+1)]!3,1,((me/2)-1)] (2997:0:2 - 1)
		IfNotBlocked
		reached[0][2900] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]);
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", 1); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((((int)((P0 *)_this)->me)/2)-1)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ], 0, 3, 1, ((((int)((P0 *)_this)->me)/2)-1), 3);
		/* merge: inq[1] = (inq[1]+1)(2997, 2901, 2997) */
		reached[0][2901] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[1]);
		now.inq[1] = (((int)now.inq[1])+1);
#ifdef VAR_RANGES
		logval("inq[1]", ((int)now.inq[1]));
#endif
		;
		/* merge: .(goto)(2997, 2905, 2997) */
		reached[0][2905] = 1;
		;
		/* merge: hreplied[((me*2)+1)] = 1(2997, 2907, 2997) */
		reached[0][2907] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+1)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 2911, 2997) */
		reached[0][2911] = 1;
		;
		/* merge: .(goto)(2997, 2947, 2997) */
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 2; goto P999; /* 7 */
	case 996: // STATE 2903 - protocol.pml:124 - [(1)] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2903] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2905, 2997) */
		reached[0][2905] = 1;
		;
		/* merge: hreplied[((me*2)+1)] = 1(2997, 2907, 2997) */
		reached[0][2907] = 1;
		(trpt+1)->bup.oval = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+1)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 2911, 2997) */
		reached[0][2911] = 1;
		;
		/* merge: .(goto)(2997, 2947, 2997) */
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 6 */
	case 997: // STATE 2907 - protocol.pml:381 - [hreplied[((me*2)+1)] = 1] (0:2997:1 - 3)
		IfNotBlocked
		reached[0][2907] = 1;
		(trpt+1)->bup.oval = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+1)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: .(goto)(2997, 2911, 2997) */
		reached[0][2911] = 1;
		;
		/* merge: .(goto)(2997, 2947, 2997) */
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 998: // STATE 2909 - protocol.pml:382 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2909] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2911, 2997) */
		reached[0][2911] = 1;
		;
		/* merge: .(goto)(2997, 2947, 2997) */
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 4 */
	case 999: // STATE 2913 - protocol.pml:386 - [served[((me*2)+1)] = 1] (0:2944:2 - 1)
		IfNotBlocked
		reached[0][2913] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]);
		now.served[ Index(((((P0 *)_this)->me*2)+1), 12) ] = 1;
#ifdef VAR_RANGES
		logval("served[((Agent:me*2)+1)]", ((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]));
#endif
		;
		/* merge: fresh[me] = 1(2944, 2914, 2944) */
		reached[0][2914] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.fresh[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("fresh[Agent:me]", ((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 1000: // STATE 2915 - protocol.pml:389 - [((hloc[me]==0))] (2941:0:1 - 1)
		IfNotBlocked
		reached[0][2915] = 1;
		if (!((((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==0)))
			continue;
		/* merge: hloc[me] = 2(0, 2916, 2941) */
		reached[0][2916] = 1;
		(trpt+1)->bup.oval = ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = 2;
#ifdef VAR_RANGES
		logval("hloc[Agent:me]", ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 1001: // STATE 2917 - protocol.pml:353 - [atprov[me] = 1] (0:2938:2 - 1)
		IfNotBlocked
		reached[0][2917] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: i = 0(2938, 2918, 2938) */
		reached[0][2918] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 0;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2939, 2938) */
		reached[0][2939] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 1002: // STATE 2919 - protocol.pml:356 - [((i<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2919] = 1;
		if (!((((int)((P0 *)_this)->i)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 1003: // STATE 2920 - protocol.pml:358 - [((served[((me*2)+i)]&&!(hreplied[((me*2)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2920] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])&& !(((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 1004: // STATE 2921 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2923:0:0 - 1)
		IfNotBlocked
		reached[0][2921] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2922, 2923) */
		reached[0][2922] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 1005: // STATE 2923 - protocol.pml:122 - [link[((me*6)+i)]!3,i,((me/2)-1)] (2938:0:3 - 1)
		IfNotBlocked
		reached[0][2923] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->i)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((((int)((P0 *)_this)->me)/2)-1)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 3, ((int)((P0 *)_this)->i), ((((int)((P0 *)_this)->me)/2)-1), 3);
		/* merge: inq[i] = (inq[i]+1)(2938, 2924, 2938) */
		reached[0][2924] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2938, 2928, 2938) */
		reached[0][2928] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2938, 2930, 2938) */
		reached[0][2930] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2938, 2934, 2938) */
		reached[0][2934] = 1;
		;
		/* merge: i = (i+1)(2938, 2935, 2938) */
		reached[0][2935] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2939, 2938) */
		reached[0][2939] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 1006: // STATE 2926 - protocol.pml:124 - [(1)] (2938:0:2 - 1)
		IfNotBlocked
		reached[0][2926] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2938, 2928, 2938) */
		reached[0][2928] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2938, 2930, 2938) */
		reached[0][2930] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2938, 2934, 2938) */
		reached[0][2934] = 1;
		;
		/* merge: i = (i+1)(2938, 2935, 2938) */
		reached[0][2935] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2939, 2938) */
		reached[0][2939] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 1007: // STATE 2930 - protocol.pml:359 - [hreplied[((me*2)+i)] = 1] (0:2938:2 - 3)
		IfNotBlocked
		reached[0][2930] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2938, 2934, 2938) */
		reached[0][2934] = 1;
		;
		/* merge: i = (i+1)(2938, 2935, 2938) */
		reached[0][2935] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2939, 2938) */
		reached[0][2939] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 1008: // STATE 2932 - protocol.pml:360 - [(1)] (2938:0:1 - 1)
		IfNotBlocked
		reached[0][2932] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2938, 2934, 2938) */
		reached[0][2934] = 1;
		;
		/* merge: i = (i+1)(2938, 2935, 2938) */
		reached[0][2935] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2939, 2938) */
		reached[0][2939] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 1009: // STATE 2935 - protocol.pml:362 - [i = (i+1)] (0:2938:1 - 3)
		IfNotBlocked
		reached[0][2935] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2939, 2938) */
		reached[0][2939] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 1010: // STATE 2942 - protocol.pml:391 - [(1)] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2942] = 1;
		if (!(1))
			continue;
		/* merge: hloc[me] = 1(2997, 2943, 2997) */
		reached[0][2943] = 1;
		(trpt+1)->bup.oval = ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("hloc[Agent:me]", ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(2997, 2945, 2997) */
		reached[0][2945] = 1;
		;
		/* merge: .(goto)(2997, 2947, 2997) */
		reached[0][2947] = 1;
		;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 1011: // STATE 2952 - protocol.pml:413 - [.(goto)] (0:2997:0 - 2)
		IfNotBlocked
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 1012: // STATE 2950 - protocol.pml:412 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2950] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2997, 2952, 2997) */
		reached[0][2952] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 1013: // STATE 2955 - protocol.pml:504 - [((((me>=2)&&!(broken[me]))&&(hloc[me]==1)))] (2985:0:1 - 1)
		IfNotBlocked
		reached[0][2955] = 1;
		if (!((((((int)((P0 *)_this)->me)>=2)&& !(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))&&(((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==1))))
			continue;
		/* merge: hloc[me] = 2(0, 2956, 2985) */
		reached[0][2956] = 1;
		(trpt+1)->bup.oval = ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = 2;
#ifdef VAR_RANGES
		logval("hloc[Agent:me]", ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		_m = 3; goto P999; /* 1 */
	case 1014: // STATE 2957 - protocol.pml:505 - [(((served[((me*2)+0)]||served[((me*2)+1)])&&!(atprov[me])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2957] = 1;
		if (!(((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))&& !(((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 1015: // STATE 2958 - protocol.pml:353 - [atprov[me] = 1] (0:2979:2 - 1)
		IfNotBlocked
		reached[0][2958] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = 1;
#ifdef VAR_RANGES
		logval("atprov[Agent:me]", ((int)now.atprov[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: i = 0(2979, 2959, 2979) */
		reached[0][2959] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = 0;
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2980, 2979) */
		reached[0][2980] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 1016: // STATE 2960 - protocol.pml:356 - [((i<2))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2960] = 1;
		if (!((((int)((P0 *)_this)->i)<2)))
			continue;
		_m = 3; goto P999; /* 0 */
	case 1017: // STATE 2961 - protocol.pml:358 - [((served[((me*2)+i)]&&!(hreplied[((me*2)+i)])))] (0:0:0 - 1)
		IfNotBlocked
		reached[0][2961] = 1;
		if (!((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])&& !(((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ])))))
			continue;
		_m = 3; goto P999; /* 0 */
	case 1018: // STATE 2962 - protocol.pml:120 - [(!(kc[((me*6)+i)]))] (2964:0:0 - 1)
		IfNotBlocked
		reached[0][2962] = 1;
		if (!( !(((int)now.kc[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))))
			continue;
		/* merge: assert(nfull(link[((me*6)+i)]))(0, 2963, 2964) */
		reached[0][2963] = 1;
		spin_assert((!q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ])), "(!q_full(link[((me*6)+i)]))", II, tt, t);
		_m = 3; goto P999; /* 1 */
	case 1019: // STATE 2964 - protocol.pml:122 - [link[((me*6)+i)]!3,i,((me/2)-1)] (2979:0:3 - 1)
		IfNotBlocked
		reached[0][2964] = 1;
		if (q_full(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]))
			continue;
#ifdef HAS_CODE
		if (readtrail && gui) {
			char simtmp[64];
			sprintf(simvals, "%d!", now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		sprintf(simtmp, "%d", 3); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((int)((P0 *)_this)->i)); strcat(simvals, simtmp);		strcat(simvals, ",");
		sprintf(simtmp, "%d", ((((int)((P0 *)_this)->me)/2)-1)); strcat(simvals, simtmp);		}
#endif
		
		qsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ], 0, 3, ((int)((P0 *)_this)->i), ((((int)((P0 *)_this)->me)/2)-1), 3);
		/* merge: inq[i] = (inq[i]+1)(2979, 2965, 2979) */
		reached[0][2965] = 1;
		(trpt+1)->bup.ovals = grab_ints(3);
		(trpt+1)->bup.ovals[0] = ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]);
		now.inq[ Index(((P0 *)_this)->i, 6) ] = (((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ])+1);
#ifdef VAR_RANGES
		logval("inq[Agent:i]", ((int)now.inq[ Index(((int)((P0 *)_this)->i), 6) ]));
#endif
		;
		/* merge: .(goto)(2979, 2969, 2979) */
		reached[0][2969] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2979, 2971, 2979) */
		reached[0][2971] = 1;
		(trpt+1)->bup.ovals[1] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2979, 2975, 2979) */
		reached[0][2975] = 1;
		;
		/* merge: i = (i+1)(2979, 2976, 2979) */
		reached[0][2976] = 1;
		(trpt+1)->bup.ovals[2] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2980, 2979) */
		reached[0][2980] = 1;
		;
		_m = 2; goto P999; /* 6 */
	case 1020: // STATE 2967 - protocol.pml:124 - [(1)] (2979:0:2 - 1)
		IfNotBlocked
		reached[0][2967] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2979, 2969, 2979) */
		reached[0][2969] = 1;
		;
		/* merge: hreplied[((me*2)+i)] = 1(2979, 2971, 2979) */
		reached[0][2971] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2979, 2975, 2979) */
		reached[0][2975] = 1;
		;
		/* merge: i = (i+1)(2979, 2976, 2979) */
		reached[0][2976] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2980, 2979) */
		reached[0][2980] = 1;
		;
		_m = 3; goto P999; /* 5 */
	case 1021: // STATE 2971 - protocol.pml:359 - [hreplied[((me*2)+i)] = 1] (0:2979:2 - 3)
		IfNotBlocked
		reached[0][2971] = 1;
		(trpt+1)->bup.ovals = grab_ints(2);
		(trpt+1)->bup.ovals[0] = ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]);
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = 1;
#ifdef VAR_RANGES
		logval("hreplied[((Agent:me*2)+Agent:i)]", ((int)now.hreplied[ Index(((((int)((P0 *)_this)->me)*2)+((int)((P0 *)_this)->i)), 12) ]));
#endif
		;
		/* merge: .(goto)(2979, 2975, 2979) */
		reached[0][2975] = 1;
		;
		/* merge: i = (i+1)(2979, 2976, 2979) */
		reached[0][2976] = 1;
		(trpt+1)->bup.ovals[1] = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2980, 2979) */
		reached[0][2980] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 1022: // STATE 2973 - protocol.pml:360 - [(1)] (2979:0:1 - 1)
		IfNotBlocked
		reached[0][2973] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(2979, 2975, 2979) */
		reached[0][2975] = 1;
		;
		/* merge: i = (i+1)(2979, 2976, 2979) */
		reached[0][2976] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2980, 2979) */
		reached[0][2980] = 1;
		;
		_m = 3; goto P999; /* 3 */
	case 1023: // STATE 2976 - protocol.pml:362 - [i = (i+1)] (0:2979:1 - 3)
		IfNotBlocked
		reached[0][2976] = 1;
		(trpt+1)->bup.oval = ((int)((P0 *)_this)->i);
		((P0 *)_this)->i = (((int)((P0 *)_this)->i)+1);
#ifdef VAR_RANGES
		logval("Agent:i", ((int)((P0 *)_this)->i));
#endif
		;
		/* merge: .(goto)(0, 2980, 2979) */
		reached[0][2980] = 1;
		;
		_m = 3; goto P999; /* 1 */
	case 1024: // STATE 2984 - protocol.pml:505 - [(1)] (2997:0:0 - 1)
		IfNotBlocked
		reached[0][2984] = 1;
		if (!(1))
			continue;
		/* merge: .(goto)(0, 2986, 2997) */
		reached[0][2986] = 1;
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 1025: // STATE 2988 - protocol.pml:508 - [(((((((me>=2)&&!(broken[me]))&&(hloc[me]==2))&&!((served[((me*2)+0)]||served[((me*2)+1)])))&&!((((ex[((me*2)+0)]&&!(dec[((me*2)+0)]))&&bsent[((me*2)+0)])&&mserv[((me*2)+0)])))&&!((((ex[((me*2)+1)]&&!(dec[((me*2)+1)]))&&bsent[((me*2)+1)])&&mserv[((me*2)+1)]))))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2988] = 1;
		if (!(((((((((int)((P0 *)_this)->me)>=2)&& !(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))&&(((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==2))&& !((((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])||((int)now.served[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))&& !((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ])))&&((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))&&((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+0), 12) ]))))&& !((((((int)now.ex[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])&& !(((int)now.dec[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ])))&&((int)now.bsent[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))&&((int)now.mserv[ Index(((((int)((P0 *)_this)->me)*2)+1), 12) ]))))))
			continue;
		/* merge: hloc[me] = 3(0, 2989, 2997) */
		reached[0][2989] = 1;
		(trpt+1)->bup.oval = ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = 3;
#ifdef VAR_RANGES
		logval("hloc[Agent:me]", ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 1026: // STATE 2991 - protocol.pml:510 - [((((me>=2)&&!(broken[me]))&&(hloc[me]==3)))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2991] = 1;
		if (!((((((int)((P0 *)_this)->me)>=2)&& !(((int)now.broken[ Index(((int)((P0 *)_this)->me), 6) ])))&&(((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])==3))))
			continue;
		/* merge: hloc[me] = 0(0, 2992, 2997) */
		reached[0][2992] = 1;
		(trpt+1)->bup.oval = ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("hloc[Agent:me]", ((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 1027: // STATE 2994 - protocol.pml:512 - [((((me>=2)&&fresh[me])&&(hloc[me]!=0)))] (2997:0:1 - 1)
		IfNotBlocked
		reached[0][2994] = 1;
		if (!((((((int)((P0 *)_this)->me)>=2)&&((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]))&&(((int)now.hloc[ Index(((int)((P0 *)_this)->me), 6) ])!=0))))
			continue;
		/* merge: fresh[me] = 0(0, 2995, 2997) */
		reached[0][2995] = 1;
		(trpt+1)->bup.oval = ((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]);
		now.fresh[ Index(((P0 *)_this)->me, 6) ] = 0;
#ifdef VAR_RANGES
		logval("fresh[Agent:me]", ((int)now.fresh[ Index(((int)((P0 *)_this)->me), 6) ]));
#endif
		;
		/* merge: .(goto)(0, 2998, 2997) */
		reached[0][2998] = 1;
		;
		_m = 3; goto P999; /* 2 */
	case 1028: // STATE 3001 - protocol.pml:515 - [-end-] (0:0:0 - 1)
		IfNotBlocked
		reached[0][3001] = 1;
		if (!delproc(1, II)) continue;
		_m = 3; goto P999; /* 0 */
	case  _T5:	/* np_ */
		if (!((!(trpt->o_pm&4) && !(trpt->tau&128))))
			continue;
		/* else fall through */
	case  _T2:	/* true */
		_m = 3; goto P999;
#undef rand
	}

